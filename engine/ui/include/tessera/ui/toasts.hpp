#pragma once
// Short messages in the view's lower right corner that fade after a few seconds: a reload that succeeded
// (what was rebuilt, in how many ms), a screenshot's path, a save, an undo. Errors stay longer, in red.
#include <deque>
#include <string>

namespace tessera::ui {

class Toasts {
public:
    void push(std::string text, bool error, double now);
    // Draws those still shown at `now` (seconds, the window's clock) over a view of width x height.
    void draw(double now, int width, int height);

private:
    struct Toast {
        std::string text;
        bool error = false;
        double until = 0.0;
    };
    std::deque<Toast> mToasts;
};

}  // namespace tessera::ui

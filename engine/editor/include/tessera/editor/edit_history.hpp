#pragma once
// Undo and redo of every edit the editor makes. An edit is recorded after it was made, as the values before
// and after and the function that sets them; undo sets "before", redo sets "after". Continuous changes of one
// value (a drag over many frames) merge into one step while they carry the same merge key and the step stays
// open; closeMerge() ends it (the drag was released). Saving marks a step, so "unsaved" is exact: undoing
// back to the saved state is not dirty. Each step belongs to a document (the file it edits: "" is the scene,
// a material's or a pipeline's path otherwise): one history for the artist's Ctrl+Z, "unsaved" per file.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace tessera::editor {

class EditHistory {
public:
    // Records a change of a value of type T that was already made.
    template <class T>
    void change(std::string label, std::string mergeKey, T before, T after, std::function<void(const T&)> set, std::string document = {}) {
        auto step = std::make_unique<ValueStep<T>>(std::move(before), std::move(after), std::move(set));
        step->label = std::move(label);
        step->mergeKey = std::move(mergeKey);
        step->document = std::move(document);
        push(std::move(step));
    }
    // Records an edit given by what undoes and redoes it (adding or removing an object): never merged.
    void record(std::string label, std::function<void()> undo, std::function<void()> redo, std::string document = {});

    bool undo();  // false when there is nothing to undo
    bool redo();
    void closeMerge() { mOpen = false; }

    [[nodiscard]] bool canUndo() const { return mPosition > 0; }
    [[nodiscard]] bool canRedo() const { return mPosition < mSteps.size(); }
    [[nodiscard]] std::string undoLabel() const { return canUndo() ? mSteps[mPosition - 1]->label : std::string(); }
    [[nodiscard]] std::string redoLabel() const { return canRedo() ? mSteps[mPosition]->label : std::string(); }
    [[nodiscard]] std::size_t size() const { return mSteps.size(); }
    [[nodiscard]] std::size_t position() const { return mPosition; }

    // The current state of `document` is what is in its file (call after saving it, and after loading).
    void markSaved(const std::string& document = {}) { mSaved[document] = currentId(document); }
    [[nodiscard]] bool dirty(const std::string& document = {}) const;
    // The documents with steps, dirty or not.
    [[nodiscard]] std::vector<std::string> documents() const;
    // Changes whenever the state does (an edit, a merge, an undo or redo): "has anything changed since".
    [[nodiscard]] std::uint64_t revision() const { return currentId(); }
    void clear();

private:
    struct Step {
        virtual ~Step() = default;
        virtual void undo() = 0;
        virtual void redo() = 0;
        // Takes `next`'s "after" when it changes the same value; false when it cannot.
        virtual bool absorb(Step& next) = 0;
        std::string label;
        std::string mergeKey;
        std::string document;
        std::uint64_t id = 0;
    };
    template <class T>
    struct ValueStep final : Step {
        ValueStep(T b, T a, std::function<void(const T&)> s) : before(std::move(b)), after(std::move(a)), set(std::move(s)) {}
        void undo() override { set(before); }
        void redo() override { set(after); }
        bool absorb(Step& next) override {
            auto* same = dynamic_cast<ValueStep<T>*>(&next);
            if (!same) return false;
            after = std::move(same->after);
            return true;
        }
        T before, after;
        std::function<void(const T&)> set;
    };
    struct FunctionStep;

    void push(std::unique_ptr<Step> step);
    [[nodiscard]] std::uint64_t currentId() const { return mPosition == 0 ? 0 : mSteps[mPosition - 1]->id; }
    // The id of the newest done step of `document` (0: none): its state, as far as the history knows.
    [[nodiscard]] std::uint64_t currentId(const std::string& document) const;

    std::vector<std::unique_ptr<Step>> mSteps;
    std::size_t mPosition = 0;  // steps before it are done
    bool mOpen = false;         // the top step may absorb the next one of its merge key
    std::uint64_t mNextId = 1;
    std::map<std::string, std::uint64_t> mSaved;  // per document: currentId(document) when it was saved
};

}  // namespace tessera::editor

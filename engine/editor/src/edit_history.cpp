#include "tessera/editor/edit_history.hpp"

namespace tessera::editor {

struct EditHistory::FunctionStep final : Step {
    FunctionStep(std::function<void()> u, std::function<void()> r) : undoFn(std::move(u)), redoFn(std::move(r)) {}
    void undo() override { undoFn(); }
    void redo() override { redoFn(); }
    bool absorb(Step&) override { return false; }
    std::function<void()> undoFn, redoFn;
};

void EditHistory::record(std::string label, std::function<void()> undo, std::function<void()> redo) {
    auto step = std::make_unique<FunctionStep>(std::move(undo), std::move(redo));
    step->label = std::move(label);
    push(std::move(step));
}

void EditHistory::push(std::unique_ptr<Step> step) {
    mSteps.resize(mPosition);  // a new edit after undos: the undone steps can no longer be redone
    if (mOpen && !mSteps.empty() && !step->mergeKey.empty() && mSteps.back()->mergeKey == step->mergeKey && mSteps.back()->absorb(*step)) {
        mSteps.back()->id = mNextId++;  // a different state from the one that may have been saved
        return;
    }
    step->id = mNextId++;
    mSteps.push_back(std::move(step));
    mPosition = mSteps.size();
    mOpen = !mSteps.back()->mergeKey.empty();
}

bool EditHistory::undo() {
    if (!canUndo()) return false;
    mOpen = false;
    mSteps[--mPosition]->undo();
    return true;
}

bool EditHistory::redo() {
    if (!canRedo()) return false;
    mOpen = false;
    mSteps[mPosition++]->redo();
    return true;
}

void EditHistory::clear() {
    mSteps.clear();
    mPosition = 0;
    mOpen = false;
    mSavedId = 0;
}

}  // namespace tessera::editor

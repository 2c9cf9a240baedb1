#include "tessera/editor/edit_history.hpp"

#include <algorithm>

namespace tessera::editor {

struct EditHistory::FunctionStep final : Step {
    FunctionStep(std::function<void()> u, std::function<void()> r) : undoFn(std::move(u)), redoFn(std::move(r)) {}
    void undo() override { undoFn(); }
    void redo() override { redoFn(); }
    bool absorb(Step&) override { return false; }
    std::function<void()> undoFn, redoFn;
};

void EditHistory::record(std::string label, std::function<void()> undo, std::function<void()> redo, std::string document) {
    auto step = std::make_unique<FunctionStep>(std::move(undo), std::move(redo));
    step->label = std::move(label);
    step->document = std::move(document);
    push(std::move(step));
}

std::uint64_t EditHistory::currentId(const std::string& document) const {
    for (std::size_t i = mPosition; i-- > 0;)
        if (mSteps[i]->document == document) return mSteps[i]->id;
    return 0;
}

bool EditHistory::dirty(const std::string& document) const {
    const auto saved = mSaved.find(document);
    return currentId(document) != (saved == mSaved.end() ? 0 : saved->second);
}

std::vector<std::string> EditHistory::documents() const {
    std::vector<std::string> out;
    for (const auto& step : mSteps)
        if (std::find(out.begin(), out.end(), step->document) == out.end()) out.push_back(step->document);
    return out;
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
    mSaved.clear();
}

}  // namespace tessera::editor

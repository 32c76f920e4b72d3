// The editor's Copy, Paste and Duplicate (document/clipboard.h) with the system clipboard, the
// selection and the status line.
#include <optional>
#include <string>
#include <vector>

#include "document/clipboard.h"
#include "document/item_names.h"
#include "scene/parser.h"
#include "ui/editor.h"

namespace rt {

namespace {

// "sphere 0" for one element, "3 elements" for more.
std::string elements_label(const std::vector<SceneItem>& items) {
    if (items.size() == 1) return item_label(items.front());
    return std::to_string(items.size()) + " elements";
}

}  // namespace

EditorOutcome SceneEditor::add(Addition a, const std::string& verb, const std::string& done) {
    std::string error;
    const EditorOutcome out = edit([&] { return error = apply_change(doc_, std::move(a.change)); });
    if (!error.empty()) {
        say("cannot " + verb + ": " + error);
        return out;
    }
    // What was added becomes the selection, its last element the panel's; the others name items
    // of the layout the addition made.
    if (!a.items.empty()) {
        panel_.selected = a.items.back();
        panel_.others.assign(a.items.begin(), a.items.end() - 1);
        panel_.others_layout = doc_.layout_revision;
    }
    say(done);
    return out;
}

EditorOutcome SceneEditor::copy_selection() {
    const std::vector<SceneItem> items = selection();
    if (items.empty()) {
        say("nothing to copy: select an element first");
        return {};
    }
    if (!options_.set_clipboard) {
        say("no clipboard here");
        return {};
    }
    copied_ = copied_text(doc_.state.scene, items);
    options_.set_clipboard(copied_);
    say("copied " + elements_label(items));
    return {};
}

EditorOutcome SceneEditor::paste(const Camera& view) {
    if (!options_.get_clipboard) {
        say("no clipboard here");
        return {};
    }
    const std::string text = options_.get_clipboard();
    // Objects copied from this window go where the view looks; anything else as written.
    std::optional<PasteTarget> target;
    if (!copied_.empty() && text == copied_) target = PasteTarget{view, doc_.lit.get()};
    Addition a;
    try {
        a = pasting(doc_.state.scene, text, target);
    } catch (const SceneError& e) {
        say(e.what());
        return {};
    }
    const std::string done = "pasted " + elements_label(a.items);  // before `a` is moved
    return add(std::move(a), "paste", done);
}

EditorOutcome SceneEditor::duplicate_selection(const Camera& view) {
    Addition a;
    if (const std::string why = duplicating(doc_.state.scene, selection(), view, a); !why.empty()) {
        say(why);
        return {};
    }
    const std::string done = a.items.size() == 1 ? "duplicated as " + item_label(a.items.front())
                                                 : "duplicated " + elements_label(a.items);
    return add(std::move(a), "duplicate", done);
}

}  // namespace rt

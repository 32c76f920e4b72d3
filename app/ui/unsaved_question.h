// The question asked before unsaved changes would be lost (closing the window, opening another
// file): Save, Discard or Cancel, in a modal popup at the window's centre.
#pragma once

#include <functional>
#include <string>

#include "ui/widget_rects.h"

namespace rt {

struct UnsavedQuestion {
    enum class Reason { none, close, open };
    Reason reason = Reason::none;  // none: nothing is asked
    std::string open_path;         // the file to open once answered, for Reason::open
    bool opening = false;          // the popup opens in the next frame
};

// Asks the question (the popup opens in the next frame drawn).
void ask(UnsavedQuestion& question, UnsavedQuestion::Reason reason, const std::string& open_path = {});
inline bool asking(const UnsavedQuestion& question) {
    return question.reason != UnsavedQuestion::Reason::none;
}

struct QuestionAnswer {
    bool answered = false;  // the popup closed in this frame; nothing is asked any more
    // What may go ahead now: the close or the opening of `open_path` (Save that worked, or
    // Discard); none after Cancel.
    UnsavedQuestion::Reason go_ahead = UnsavedQuestion::Reason::none;
};

// Draws the question while it is asked, about the file at `document_path`. `save` saves the
// document and says whether it worked; when it did not (the status says why) the question is
// settled as Cancel.
QuestionAnswer draw_unsaved_question(UnsavedQuestion& question, const std::string& document_path,
                                     const std::function<bool()>& save, WidgetRects& rects);

}  // namespace rt

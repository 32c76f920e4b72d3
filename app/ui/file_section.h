// The Scene panel's File section: Save, Undo and Redo, the "Save as" and "Open" paths and the
// recent files. It draws the section and says what was asked; the editor (ui/editor.h) does it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ui/widget_rects.h"

namespace rt {

struct FileSection {
    std::string recent_path;          // where the recent files are kept (empty: none kept)
    std::vector<std::string> recent;  // the recent files, newest first
    char open_path[1024] = {};
    char save_path[1024] = {};
};

// What the section's buttons asked for in a frame.
struct FileRequest {
    bool save = false, undo = false, redo = false;
    std::optional<std::string> save_as, open;
};

// The section for the document at `document_path`, with the recent files kept at `recent_path`.
FileSection make_file_section(const std::string& recent_path, const std::string& document_path);
// Puts `path` first among the recent files and writes them (when they are kept).
void remember(FileSection& files, const std::string& path);
// The document is now the file at `path`: the "Save as" field starts from it.
void show_document_path(FileSection& files, const std::string& path);

// Draws the section (a collapsing header) in the current panel.
FileRequest draw_file_section(FileSection& files, WidgetRects& rects);

}  // namespace rt

// README's parameter table, made from the parameter table (scene/parameters.h) so that the two
// cannot disagree: tests/test_readme.cpp checks that README holds exactly this text.
#pragma once

#include <string>

namespace rt::cli {

// A Markdown table: one row per parameter (name, where it lives, what the parser and the command
// line accept, the slider's span, the default, what it means).
std::string parameter_table_markdown();

}  // namespace rt::cli

#pragma once
// A whole-window screen of centred text on mid grey, optionally with a fixation cross at the
// centre: what experiments show between stimuli (instructions, prompts, rest breaks).

#include <string>

namespace rubble::ui {

void message_screen(const std::string& title, const std::string& text, bool fixation_cross);

}  // namespace rubble::ui

#pragma once
// GLSL source files with `#include "file.glsl"` (resolved relative to the including file, once
// per file) and `#define`s injected after `#version`. `#line` directives keep the driver's line
// numbers pointing at the right file, so compile errors name file and line.

#include <filesystem>
#include <string>
#include <vector>

#include "rubble/core/result.hpp"

namespace rubble::render {

// The shader directory: $RUBBLE_SHADER_DIR if set, else the source tree's shaders/.
std::filesystem::path shader_dir();

struct ShaderSource {
  std::string text;                // ready for glShaderSource
  std::vector<std::string> files;  // files[i] is the file that #line source number i means
};

// Loads `file` (relative to shader_dir() unless absolute) with its includes; `defines` are
// "NAME" or "NAME VALUE". Errors name the file and line of a missing include or a cycle.
Result<ShaderSource> load_shader_source(const std::filesystem::path& file,
                                        const std::vector<std::string>& defines = {});

// Rewrites a driver's info log ("0:12(3): error: ..." from Mesa, "0(12) : error ..." from
// NVIDIA) so each message starts with "file:line: ".
std::string map_shader_log(const std::string& log, const std::vector<std::string>& files);

}  // namespace rubble::render

#include "rubble/render/shader_source.hpp"

#include <cctype>
#include <cstdlib>
#include <sstream>

#include "rubble/core/file.hpp"

namespace rubble::render {
namespace {

struct Loader {
  ShaderSource out;
  std::vector<std::filesystem::path> stack;  // files being expanded, to catch include cycles
  std::vector<std::filesystem::path> done;   // each file is included once

  Result<void> expand(const std::filesystem::path& path, const std::vector<std::string>& defines,
                      bool top) {
    for (const auto& p : stack)
      if (p == path) return make_error(path.filename().string(), ": #include cycle");
    for (const auto& p : done)
      if (p == path) return success();
    auto bytes = read_text_file(path);
    if (!bytes) return bytes.error();
    const int id = static_cast<int>(out.files.size());
    out.files.push_back(path.filename().string());
    stack.push_back(path);
    std::istringstream in(bytes.value());
    std::string line;
    int number = 0;
    if (!top) out.text += str("#line 1 ", id, "\n");
    while (std::getline(in, line)) {
      ++number;
      std::size_t i = line.find_first_not_of(" \t");
      const std::string_view rest = i == std::string::npos ? std::string_view() : std::string_view(line).substr(i);
      if (top && rest.starts_with("#version")) {
        out.text += line + "\n";
        for (const std::string& d : defines) out.text += "#define " + d + "\n";
        out.text += str("#line ", number + 1, " ", id, "\n");
        continue;
      }
      if (rest.starts_with("#include")) {
        const std::size_t q0 = rest.find('"');
        const std::size_t q1 = q0 == std::string_view::npos ? q0 : rest.find('"', q0 + 1);
        if (q1 == std::string_view::npos)
          return make_error(path.filename().string(), ":", number, ": #include needs a \"file\"");
        const auto included = path.parent_path() / std::string(rest.substr(q0 + 1, q1 - q0 - 1));
        if (auto ok = expand(included, {}, false); !ok)
          return make_error(path.filename().string(), ":", number, ": ", ok.error().message);
        out.text += str("#line ", number + 1, " ", id, "\n");
        continue;
      }
      out.text += line + "\n";
    }
    stack.pop_back();
    done.push_back(path);
    return success();
  }

  static Result<std::string> read_text_file(const std::filesystem::path& path) {
    return read_file_text(path, 4u << 20);
  }
};

}  // namespace

std::filesystem::path shader_dir() {
  if (const char* env = std::getenv("RUBBLE_SHADER_DIR"); env != nullptr && *env != '\0') return env;
  return RUBBLE_DEFAULT_SHADER_DIR;
}

Result<ShaderSource> load_shader_source(const std::filesystem::path& file,
                                        const std::vector<std::string>& defines) {
  Loader loader;
  const auto path = file.is_absolute() ? file : shader_dir() / file;
  if (auto ok = loader.expand(path, defines, true); !ok) return ok.error();
  return std::move(loader.out);
}

std::string map_shader_log(const std::string& log, const std::vector<std::string>& files) {
  std::istringstream in(log);
  std::string line;
  std::string out;
  while (std::getline(in, line)) {
    // Mesa: "0:12(3): error: ...". NVIDIA: "0(12) : error C0000: ...".
    std::size_t i = 0;
    auto number = [&](long& value) {
      const std::size_t start = i;
      value = 0;
      while (i < line.size() && std::isdigit(static_cast<unsigned char>(line[i])))
        value = value * 10 + (line[i++] - '0');
      return i > start;
    };
    long source = 0;
    long row = 0;
    bool parsed = false;
    std::size_t message_at = 0;
    if (number(source) && i < line.size()) {
      if (line[i] == ':' && (++i, number(row)) && i < line.size() && line[i] == '(') {
        message_at = line.find(':', i);
        parsed = message_at != std::string::npos;
      } else if (line[i] == '(' && (++i, number(row)) && i < line.size() && line[i] == ')') {
        message_at = line.find(':', i);
        parsed = message_at != std::string::npos;
      }
    }
    if (parsed && source >= 0 && static_cast<std::size_t>(source) < files.size()) {
      std::size_t m = message_at + 1;
      while (m < line.size() && line[m] == ' ') ++m;
      out += str(files[static_cast<std::size_t>(source)], ":", row, ": ", line.substr(m), "\n");
    } else if (!line.empty()) {
      out += line + "\n";
    }
  }
  return out;
}

}  // namespace rubble::render

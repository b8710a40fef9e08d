#include "cli/input_script.hpp"

#include <algorithm>
#include <sstream>

#include "cli/options.hpp"
#include "rubble/core/file.hpp"

namespace rubble::cli {
namespace {

constexpr std::uint64_t kMaxFrame = 10'000'000;  // about 46 hours at 60 Hz
constexpr int kMaxCoordinate = 16384;
constexpr std::size_t kMaxEvents = 1'000'000;

std::vector<std::string> words_of(std::string_view line) {
  std::vector<std::string> words;
  std::istringstream in{std::string(line)};
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

bool is_button(const std::string& b) { return b == "left" || b == "right" || b == "middle"; }

}  // namespace

Result<InputScript> parse_input_script(std::string_view text, const std::string& source) {
  InputScript script;
  int line_no = 0;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++line_no;
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    const std::vector<std::string> w = words_of(line);
    if (w.empty()) continue;
    auto fail = [&](const std::string& why) { return make_error(source, ":", line_no, ": ", why); };
    const auto frame = parse_unsigned(w[0]);
    if (!frame || *frame > kMaxFrame)
      return fail("a line starts with its frame, a whole number in [0, " + std::to_string(kMaxFrame) + "], got '" +
                  w[0] + "'");
    if (w.size() < 2) return fail("frame " + w[0] + " names no event");
    const std::string& event = w[1];
    // Integers args[from..from+n), each in [lo, hi].
    auto ints = [&](std::size_t from, std::size_t n, int lo, int hi, std::vector<int>& out) -> std::string {
      if (w.size() != from + n)
        return "'" + event + "' takes " + std::to_string(n + from - 2) + " values, got " + std::to_string(w.size() - 2);
      for (std::size_t i = from; i < from + n; ++i) {
        const auto v = parse_integer(w[i]);
        if (!v || *v < lo || *v > hi)
          return "'" + event + "': '" + w[i] + "' is not a whole number in [" + std::to_string(lo) + ", " +
                 std::to_string(hi) + "]";
        out.push_back(static_cast<int>(*v));
      }
      return "";
    };
    ScriptedInput in;
    in.frame = *frame;
    in.line = line_no;
    std::vector<int> v;
    auto add = [&](ScriptedInput e) { script.events.push_back(std::move(e)); };
    if (event == "key" || event == "press") {
      const bool press = event == "press";
      if (w.size() != (press ? 3u : 4u))
        return fail(press ? "'press' takes a key name" : "'key' takes a key name and down or up");
      in.name = w[2];
      std::replace(in.name.begin(), in.name.end(), '_', ' ');
      if (press) {
        in.kind = ScriptedInput::Kind::KeyDown;
        add(in);
        in.kind = ScriptedInput::Kind::KeyUp;
        ++in.frame;
      } else if (w[3] == "down" || w[3] == "up") {
        in.kind = w[3] == "down" ? ScriptedInput::Kind::KeyDown : ScriptedInput::Kind::KeyUp;
      } else {
        return fail("'key' takes down or up after the key name, got '" + w[3] + "'");
      }
      add(in);
    } else if (event == "look" || event == "move") {
      const bool look = event == "look";
      if (auto p = look ? ints(2, 2, -kMaxCoordinate, kMaxCoordinate, v) : ints(2, 2, 0, kMaxCoordinate, v); !p.empty())
        return fail(p);
      in.kind = look ? ScriptedInput::Kind::Look : ScriptedInput::Kind::Move;
      in.x = v[0];
      in.y = v[1];
      add(in);
    } else if (event == "button" || event == "click" || event == "drag") {
      if (w.size() < 3 || !is_button(w[2])) return fail("'" + event + "' takes a button: left, right or middle");
      in.name = w[2];
      // A button or click without a position is where the pointer is (a captured mouse).
      if (event == "button") {
        if (w.size() < 4 || (w[3] != "down" && w[3] != "up")) return fail("'button' takes down or up after the button");
        in.x = in.y = -1;
        if (w.size() != 4) {
          if (auto p = ints(4, 2, 0, kMaxCoordinate, v); !p.empty()) return fail(p);
          in.x = v[0];
          in.y = v[1];
        }
        in.kind = w[3] == "down" ? ScriptedInput::Kind::ButtonDown : ScriptedInput::Kind::ButtonUp;
        add(in);
      } else if (event == "click") {
        in.x = in.y = -1;
        if (w.size() != 3) {
          if (auto p = ints(3, 2, 0, kMaxCoordinate, v); !p.empty()) return fail(p);
          in.x = v[0];
          in.y = v[1];
          in.kind = ScriptedInput::Kind::Move;
          add(in);
        }
        in.kind = ScriptedInput::Kind::ButtonDown;
        add(in);
        in.kind = ScriptedInput::Kind::ButtonUp;
        ++in.frame;
        add(in);
      } else {
        if (auto p = ints(3, 4, 0, kMaxCoordinate, v); !p.empty()) return fail(p);
        constexpr int kSteps = 4;
        in.kind = ScriptedInput::Kind::Move;
        in.x = v[0];
        in.y = v[1];
        add(in);
        in.kind = ScriptedInput::Kind::ButtonDown;
        add(in);
        for (int s = 1; s <= kSteps; ++s) {
          ++in.frame;
          in.kind = ScriptedInput::Kind::Move;
          in.x = v[0] + (v[2] - v[0]) * s / kSteps;
          in.y = v[1] + (v[3] - v[1]) * s / kSteps;
          add(in);
        }
        ++in.frame;
        in.kind = ScriptedInput::Kind::ButtonUp;
        add(in);
      }
    } else if (event == "wheel") {
      if (auto p = ints(2, 1, -100, 100, v); !p.empty()) return fail(p);
      in.kind = ScriptedInput::Kind::Wheel;
      in.y = v[0];
      add(in);
    } else if (event == "text" || event == "screenshot") {
      if (w.size() != 3) return fail("'" + event + "' takes one word");
      in.kind = event == "text" ? ScriptedInput::Kind::Text : ScriptedInput::Kind::Screenshot;
      in.name = w[2];
      if (in.kind == ScriptedInput::Kind::Screenshot &&
          (in.name.find('/') != std::string::npos || in.name.size() < 5 ||
           in.name.compare(in.name.size() - 4, 4, ".png") != 0))
        return fail("'screenshot' takes a file name ending in .png, without a folder (it goes under --out), got '" +
                    in.name + "'");
      add(in);
    } else if (event == "resize") {
      if (auto p = ints(2, 2, 64, 8192, v); !p.empty()) return fail(p);
      in.kind = ScriptedInput::Kind::Resize;
      in.x = v[0];
      in.y = v[1];
      add(in);
    } else if (event == "quit") {
      if (w.size() != 2) return fail("'quit' takes no values");
      in.kind = ScriptedInput::Kind::Quit;
      add(in);
    } else {
      return fail("unknown event '" + event +
                  "' (key, press, look, move, button, click, drag, wheel, text, screenshot, resize, quit)");
    }
    if (script.events.size() > kMaxEvents)
      return make_error(source, ": more than ", kMaxEvents, " events; split the script");
  }
  std::stable_sort(script.events.begin(), script.events.end(),
                   [](const ScriptedInput& a, const ScriptedInput& b) { return a.frame < b.frame; });
  return script;
}

Result<InputScript> load_input_script(const std::string& path) {
  auto text = read_file_text(path, 4u << 20);
  if (!text) return text.error();
  return parse_input_script(text.value(), path);
}

}  // namespace rubble::cli

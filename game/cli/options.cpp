#include "cli/options.hpp"

#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace rubble::cli {

CLI::Option* add_data_option(CLI::App* cmd, std::string& dir) {
  return cmd->add_option("--data", dir,
                         "Shared test data directory (vox/, raw/); default $RUBBLE_DATA, else ../shared/testdata");
}

std::filesystem::path data_dir_from(const std::string& option) {
  return option.empty() ? scenes::default_data_dir() : std::filesystem::path(option);
}

int& exit_code() {
  static int code = 0;
  return code;
}

bool NumberRange::contains(double v) const {
  // Every option with an open low bound stores a float (--spacing, --camera's distance), and
  // a positive double such as 1e-50 is 0 as a float: the bound must hold for what is stored.
  return std::isfinite(v) && v <= hi && (lo_open ? v > lo && static_cast<float>(v) > lo : v >= lo);
}

std::string NumberRange::text() const {
  std::ostringstream out;
  out << (lo_open ? "(" : "[") << lo << ", " << hi << "]";
  return out.str();
}

namespace {

std::string_view trimmed(std::string_view t) {
  while (!t.empty() && (t.front() == ' ' || t.front() == '\t')) t.remove_prefix(1);
  while (!t.empty() && (t.back() == ' ' || t.back() == '\t')) t.remove_suffix(1);
  if (t.size() > 1 && t.front() == '+' && t[1] != '-' && t[1] != '+') t.remove_prefix(1);
  return t;
}

template <class T>
std::optional<T> parse_whole(std::string_view text) {
  text = trimmed(text);
  if (text.empty()) return std::nullopt;
  T value{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

// What a user typed, printable in a message (at most 40 characters).
std::string shown(std::string_view text) {
  return std::string(text.substr(0, 40)) + (text.size() > 40 ? "..." : "");
}

}  // namespace

std::optional<double> parse_number(std::string_view text) { return parse_whole<double>(text); }
std::optional<std::int64_t> parse_integer(std::string_view text) { return parse_whole<std::int64_t>(text); }
std::optional<std::uint64_t> parse_unsigned(std::string_view text) {
  if (!trimmed(text).empty() && trimmed(text).front() == '-') return std::nullopt;
  return parse_whole<std::uint64_t>(text);
}

std::string number_problem(std::string_view text, const NumberRange& range) {
  const auto v = parse_number(text);
  if (v && range.contains(*v)) return {};
  // contains() said no: a finite number above lo and at most hi failed only as a float.
  const bool underflows = range.lo_open && v && std::isfinite(*v) && *v > range.lo && *v <= range.hi;
  std::ostringstream out;
  out << "must be a finite number in " << range.text() << ", got " << shown(text);
  if (underflows) out << " (which is " << static_cast<float>(*v) << " in single precision)";
  return out.str();
}

CLI::Validator finite_in(double lo, double hi) {
  const NumberRange range{lo, hi, false};
  return CLI::Validator([range](std::string& text) { return number_problem(text, range); },
                        "FINITE in " + range.text());
}

CLI::Validator positive_finite_at_most(double hi) {
  const NumberRange range{0.0, hi, true};
  return CLI::Validator([range](std::string& text) { return number_problem(text, range); },
                        "FINITE in " + range.text());
}

CLI::Validator integer_in(std::int64_t lo, std::int64_t hi) {
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        const auto v = parse_integer(text);
        if (v && *v >= lo && *v <= hi) return {};
        return "must be an integer in " + range + ", got " + shown(text);
      },
      "INT in " + range);
}

CLI::Validator unsigned_in(std::uint64_t lo, std::uint64_t hi) {
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        const auto v = parse_unsigned(text);
        if (v && *v >= lo && *v <= hi) return {};
        return "must be an integer in " + range + ", got " + shown(text);
      },
      "UINT in " + range);
}

CLI::Option* add_threads_option(CLI::App* cmd, int& threads, const std::string& help) {
  return cmd->add_option("--threads", threads, help)->check(integer_in(0, kMaxThreads));
}

Result<std::vector<float>> parse_number_list(std::string_view text, std::string_view option,
                                             std::span<const NumberField> fields) {
  std::vector<float> values;
  std::size_t start = 0;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const std::size_t comma = text.find(',', start);
    const bool last = i + 1 == fields.size();
    if ((comma == std::string_view::npos) != last) break;
    const std::string_view item = text.substr(start, last ? std::string_view::npos : comma - start);
    if (const std::string problem = number_problem(item, fields[i].range); !problem.empty())
      return make_error(option, ": ", fields[i].name, " ", problem);
    values.push_back(static_cast<float>(*parse_number(item)));
    start = comma + 1;
  }
  if (values.size() != fields.size()) {
    std::string names;
    for (const NumberField& f : fields) names += (names.empty() ? "" : ",") + std::string(f.name);
    return make_error(option, ": '", shown(text), "' is not ", fields.size(), " comma-separated numbers (", names,
                      ")");
  }
  return values;
}

Result<glm::ivec2> parse_size(const std::string& text) {
  const auto x = text.find('x');
  if (x != std::string::npos) {
    const auto w = parse_integer(std::string_view(text).substr(0, x));
    const auto h = parse_integer(std::string_view(text).substr(x + 1));
    if (w && h && *w >= 1 && *h >= 1 && *w <= 8192 && *h <= 8192)
      return glm::ivec2(static_cast<int>(*w), static_cast<int>(*h));
  }
  return make_error("--size: '", shown(text), "' is not WIDTHxHEIGHT (integers in 1..8192 each)");
}

void add_raw_options(CLI::App* cmd, RawOptions& raw) {
  // The same ranges the sidecar takes (raw_io.cpp): dims 1..2^30 (the volume limits come
  // after), spacing positive, finite and at most 1e6.
  cmd->add_option("--dims", raw.dims, ".raw: dimensions X Y Z")->expected(3)->check(integer_in(1, 1 << 30));
  cmd->add_option("--spacing", raw.spacing, ".raw: voxel spacing X Y Z")->expected(3)->check(positive_finite_at_most(1e6));
  cmd->add_option("--bits", raw.bits, ".raw: bits per voxel")->check(CLI::IsMember({8, 16}));
  cmd->add_option("--endian", raw.endian, ".raw: byte order of 16-bit data")->check(CLI::IsMember({"little", "big"}));
}

Result<void> check_options_apply(const CLI::App& cmd, const std::vector<std::string>& files) {
  static constexpr const char* kScalarOnly[] = {"--dims", "--spacing", "--bits", "--endian", "--iso", "--tf"};
  static constexpr const char* kVoxOnly[] = {"--model"};
  const auto given = [&](const char* name) {
    const CLI::Option* o = cmd.get_option_no_throw(name);
    return o != nullptr && o->count() > 0;
  };
  const auto first = [&](bool vox) -> const std::string* {
    for (const std::string& f : files)
      if (scenes::is_vox_path(f) == vox) return &f;
    return nullptr;
  };
  const std::string* a_vox = first(true);
  const std::string* a_raw = first(false);
  if (a_raw == nullptr && a_vox != nullptr)
    for (const char* name : kScalarOnly)
      if (given(name))
        return make_error(name, " applies to .raw volumes (scalar data); ", *a_vox,
                          " is a MagicaVoxel file (.vox: palette-indexed models)");
  if (a_vox == nullptr && a_raw != nullptr)
    for (const char* name : kVoxOnly)
      if (given(name))
        return make_error(name, " applies to MagicaVoxel files (.vox); ", *a_raw,
                          " is read as a .raw volume (a name not ending in .vox)");
  return success();
}

scenes::RawOverrides RawOptions::overrides() const {
  scenes::RawOverrides raw;
  if (dims.size() == 3) raw.dims = glm::ivec3(dims[0], dims[1], dims[2]);
  if (spacing.size() == 3) raw.spacing = glm::vec3(spacing[0], spacing[1], spacing[2]);
  if (bits != 0) raw.bits = bits;
  if (!endian.empty()) raw.endian = endian == "big" ? voxel::Endian::Big : voxel::Endian::Little;
  return raw;
}

}  // namespace rubble::cli

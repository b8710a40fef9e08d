#include "rubble/voxel/raw_io.hpp"

#include <zlib.h>

#include <bit>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

#include "rubble/voxel/json_parse.hpp"
#include "rubble/core/file.hpp"

namespace rubble::voxel {
namespace {

using nlohmann::json;

constexpr std::uint64_t kMaxSidecarBytes = 64 * 1024;

Result<glm::ivec3> read_dims(const json& j, std::string_view source) {
  if (!j.is_array() || j.size() != 3)
    return make_error(source, ": \"dims\" must be an array of three integers, e.g. [256, 256, 113]");
  glm::ivec3 d;
  for (int i = 0; i < 3; ++i) {
    const json& e = j[static_cast<std::size_t>(i)];
    if (!e.is_number_integer()) return make_error(source, ": \"dims\" must hold integers");
    // Compared as read: 2^64-1 taken as a signed integer would be -1.
    const bool in_range = e.is_number_unsigned() ? e.get<std::uint64_t>() >= 1 && e.get<std::uint64_t>() <= (1u << 30)
                                                 : e.get<std::int64_t>() >= 1 && e.get<std::int64_t>() <= (1 << 30);
    if (!in_range) return make_error(source, ": \"dims\" value ", e.dump(), " is out of range (1..1073741824)");
    d[i] = static_cast<int>(e.get<std::int64_t>());
  }
  return d;
}

Result<glm::vec3> read_spacing(const json& j, std::string_view source) {
  if (!j.is_array() || j.size() != 3)
    return make_error(source, ": \"spacing\" must be an array of three positive numbers");
  glm::vec3 s(0.0f);
  for (int i = 0; i < 3; ++i) {
    const json& e = j[static_cast<std::size_t>(i)];
    if (!e.is_number()) return make_error(source, ": \"spacing\" must hold numbers");
    const double v = e.get<double>();
    if (!std::isfinite(v) || v <= 0.0 || v > 1e6)
      return make_error(source, ": \"spacing\" value ", v, " must be positive and finite");
    // Stored as a float, where a positive double such as 1e-50 is 0.
    s[i] = static_cast<float>(v);
    if (s[i] <= 0.0f)
      return make_error(source, ": \"spacing\" value ", v, " is 0 in single precision; it must be positive");
  }
  return s;
}

Result<RawFormat> parse_sidecar_json(const json& root, std::string_view source) {
  if (!root.is_object()) return make_error(source, ": expected a JSON object");
  RawFormat f;
  bool have_dims = false;
  for (const auto& [key, value] : root.items()) {
    if (key == "dims") {
      RUBBLE_TRY(f.dims, read_dims(value, source));
      have_dims = true;
    } else if (key == "spacing") {
      RUBBLE_TRY(f.spacing, read_spacing(value, source));
    } else if (key == "bits") {
      if (!value.is_number_integer() || (value.get<std::int64_t>() != 8 && value.get<std::int64_t>() != 16))
        return make_error(source, ": \"bits\" must be 8 or 16");
      f.bits = static_cast<int>(value.get<std::int64_t>());
    } else if (key == "endian") {
      const std::string e = value.is_string() ? value.get<std::string>() : "";
      if (e == "little") f.endian = Endian::Little;
      else if (e == "big") f.endian = Endian::Big;
      else return make_error(source, ": \"endian\" must be \"little\" or \"big\"");
    } else if (key == "compression") {
      const std::string c = value.is_string() ? value.get<std::string>() : "";
      if (c == "auto") f.compression = Compression::Auto;
      else if (c == "none") f.compression = Compression::None;
      else if (c == "gzip") f.compression = Compression::Gzip;
      else return make_error(source, ": \"compression\" must be \"auto\", \"none\" or \"gzip\"");
    } else {
      return make_error(source, ": unknown key \"", key,
                        "\" (known: dims, spacing, bits, endian, compression)");
    }
  }
  if (!have_dims) return make_error(source, ": \"dims\" is missing");
  return f;
}

// Reads exactly `expected` bytes of decompressed data; one byte more is an oversized file.
// Reading in chunks into a buffer of the expected size never lets a gzip bomb allocate more.
Result<void> read_gzip_exact(const std::filesystem::path& path, std::span<std::uint8_t> out) {
  gzFile gz = gzopen(path.c_str(), "rb");
  if (gz == nullptr) return make_error(path.string(), ": cannot open (", std::strerror(errno), ")");
  gzbuffer(gz, 256 * 1024);
  std::size_t got = 0;
  while (got < out.size()) {
    const unsigned chunk = static_cast<unsigned>(std::min<std::size_t>(out.size() - got, 1u << 24));
    const int n = gzread(gz, out.data() + got, chunk);
    if (n < 0) {
      int errnum = 0;
      std::string msg = gzerror(gz, &errnum);
      gzclose(gz);
      return make_error(path.string(), ": gzip data is corrupt (", msg, ")");
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  // One byte more must find the end: past the deflate data zlib reads the 8-byte trailer and
  // checks the CRC-32 and length there (a bad one is an error; a missing one is Z_BUF_ERROR,
  // which gzread reports as a plain end of file, so it is looked for by name).
  std::uint8_t extra = 0;
  const int more = got == out.size() ? gzread(gz, &extra, 1) : 0;
  int errnum = 0;
  const std::string msg = gzerror(gz, &errnum);
  gzclose(gz);
  if (got == out.size() && more <= 0 && errnum != Z_OK && errnum != Z_STREAM_END) {
    if (errnum == Z_BUF_ERROR)
      return make_error(path.string(), ": gzip data ends early: the stream stops before its 8-byte trailer "
                        "(CRC-32 and length), so the file is truncated and its data cannot be checked");
    return make_error(path.string(), ": gzip data is corrupt (", msg, ")");
  }
  if (got < out.size()) {
    if (errnum != Z_OK && errnum != Z_STREAM_END && !msg.empty())
      return make_error(path.string(), ": gzip data ends early (", msg, "): ", got,
                        " bytes decompressed, ", out.size(), " expected");
    return make_error(path.string(), ": file is truncated: ", got,
                      " bytes decompressed, ", out.size(), " expected for these dimensions");
  }
  if (more > 0)
    return make_error(path.string(), ": file is oversized: it decompresses to more than the ",
                      out.size(), " bytes these dimensions need (wrong dimensions or bit depth?)");
  return success();
}

Result<void> read_plain_exact(const std::filesystem::path& path, std::span<std::uint8_t> out) {
  std::error_code ec;
  const std::uint64_t size = std::filesystem::file_size(path, ec);
  if (ec) return make_error(path.string(), ": cannot read its size (", ec.message(), ")");
  if (size < out.size())
    return make_error(path.string(), ": file is truncated: ", size, " bytes, ", out.size(),
                      " expected for these dimensions");
  if (size > out.size())
    return make_error(path.string(), ": file is oversized: ", size, " bytes, ", out.size(),
                      " expected for these dimensions (wrong dimensions or bit depth?)");
  std::ifstream in(path, std::ios::binary);
  if (!in || !in.read(reinterpret_cast<char*>(out.data()), static_cast<std::streamsize>(out.size())))
    return make_error(path.string(), ": read failed");
  return success();
}

bool host_is(Endian e) {
  return (std::endian::native == std::endian::little) == (e == Endian::Little);
}

}  // namespace

bool has_gzip_magic(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char magic[2] = {0, 0};
  in.read(reinterpret_cast<char*>(magic), 2);
  return in.gcount() == 2 && magic[0] == 0x1f && magic[1] == 0x8b;
}

Result<RawFormat> parse_raw_sidecar(std::string_view json_text, std::string_view source) {
  RUBBLE_TRY(const json root, parse_json_text(json_text, source));
  return parse_sidecar_json(root, source);
}

std::string raw_sidecar_json(const RawFormat& f) {
  json j;
  j["dims"] = {f.dims.x, f.dims.y, f.dims.z};
  j["spacing"] = {f.spacing.x, f.spacing.y, f.spacing.z};
  j["bits"] = f.bits;
  j["endian"] = f.endian == Endian::Little ? "little" : "big";
  j["compression"] = f.compression == Compression::Gzip ? "gzip"
                     : f.compression == Compression::None ? "none" : "auto";
  return j.dump(2) + "\n";
}

std::filesystem::path raw_sidecar_path(const std::filesystem::path& raw_path) {
  std::filesystem::path p = raw_path;
  p += ".json";
  return p;
}

std::optional<RawFormat> raw_format_from_name(std::string_view name) {
  auto digits_at = [&](std::size_t pos, int& value) -> std::size_t {  // returns chars read
    std::size_t n = 0;
    value = 0;
    while (pos + n < name.size() && n < 5 && std::isdigit(static_cast<unsigned char>(name[pos + n])))
      value = value * 10 + (name[pos + n++] - '0');
    return n;
  };
  for (std::size_t i = 0; i < name.size(); ++i) {
    if (!std::isdigit(static_cast<unsigned char>(name[i])) ||
        (i > 0 && std::isdigit(static_cast<unsigned char>(name[i - 1]))))
      continue;
    glm::ivec3 d;
    std::size_t pos = i, n = 0;
    int axis = 0;
    for (; axis < 3; ++axis) {
      if (axis > 0) {
        if (pos >= name.size() || name[pos] != 'x') break;
        ++pos;
      }
      if ((n = digits_at(pos, d[axis])) == 0) break;
      pos += n;
    }
    if (axis < 3) continue;
    RawFormat f;
    f.dims = d;
    // The bit depth is a token after the dims: u8, u16, uint8, uint16, 8bit, 16bit, 8, 16.
    std::size_t t = pos;
    while (t < name.size()) {
      while (t < name.size() && (name[t] == '_' || name[t] == '-' || name[t] == '.')) ++t;
      std::size_t e = t;
      while (e < name.size() && name[e] != '_' && name[e] != '-' && name[e] != '.') ++e;
      const std::string_view token = name.substr(t, e - t);
      if (token == "u8" || token == "uint8" || token == "8bit" || token == "8") f.bits = 8;
      if (token == "u16" || token == "uint16" || token == "16bit" || token == "16") f.bits = 16;
      t = e;
    }
    return f;
  }
  return std::nullopt;
}

Result<RawFormat> resolve_raw_format(const std::filesystem::path& raw_path) {
  const std::filesystem::path sidecar = raw_sidecar_path(raw_path);
  std::error_code ec;
  if (std::filesystem::exists(sidecar, ec)) {
    RUBBLE_TRY(const std::string text, read_file_text(sidecar, kMaxSidecarBytes));
    return parse_raw_sidecar(text, sidecar.string());
  }
  if (auto f = raw_format_from_name(raw_path.filename().string())) return *f;
  return make_error(raw_path.string(),
                    ": a .raw file has no header; give its dimensions (--dims X Y Z, --bits 8|16) "
                    "or write a sidecar ", sidecar.string(),
                    " such as {\"dims\": [256, 256, 113], \"bits\": 16}");
}

Result<ScalarVolume> load_raw(const std::filesystem::path& path, const RawFormat& format,
                              const VolumeLimits& limits) {
  if (format.bits != 8 && format.bits != 16)
    return make_error(path.string(), ": bit depth ", format.bits, " is not supported (8 or 16)");
  const std::size_t bytes_per_voxel = static_cast<std::size_t>(format.bits / 8);
  if (auto ok = check_volume_dims(format.dims, bytes_per_voxel, limits, path.string()); !ok)
    return ok.error();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    return make_error(path.string(), std::filesystem::exists(path, ec) ? ": not a regular file"
                                                                       : ": no such file");
  // A format that names the compression must be right about it: zlib would read a plain file
  // as gzip "transparently", and a gzip file read as plain data is noise.
  const bool magic = has_gzip_magic(path);
  if (format.compression == Compression::Gzip && !magic)
    return make_error(path.string(), ": its format (sidecar ", raw_sidecar_path(path).filename().string(),
                      ") says \"compression\": \"gzip\", but the file is not gzip data (it does not start with "
                      "1f 8b); nothing was read");
  const bool gzip = format.compression == Compression::Gzip || (format.compression == Compression::Auto && magic);

  // The file's size against what the dimensions need, before any buffer is made: a plain file
  // must match exactly; a gzip file cannot expand more than zlib's ~1032:1, so one too small to
  // hold the volume is refused without allocating (and decompressing) gigabytes first.
  const std::uint64_t needed = static_cast<std::uint64_t>(format.dims.x) * static_cast<std::uint64_t>(format.dims.y) *
                               static_cast<std::uint64_t>(format.dims.z) * bytes_per_voxel;
  const std::uint64_t file_bytes = std::filesystem::file_size(path, ec);
  if (ec) return make_error(path.string(), ": cannot read its size (", ec.message(), ")");
  if (format.compression == Compression::None && magic && file_bytes != needed)
    return make_error(path.string(), ": its format (sidecar ", raw_sidecar_path(path).filename().string(),
                      ") says \"compression\": \"none\", but the file is gzip data (it starts with 1f 8b, and its ",
                      file_bytes, " bytes are not the ", needed, " of plain data); nothing was read");
  if (!gzip && file_bytes != needed)
    return make_error(path.string(), file_bytes < needed ? ": file is truncated: " : ": file is oversized: ", file_bytes,
                      " bytes, ", needed, " expected for ", dims_string(format.dims), " at ", format.bits,
                      " bits (wrong dimensions or bit depth?); nothing was allocated");
  constexpr std::uint64_t kMaxGzipRatio = 1032;
  if (gzip && needed / kMaxGzipRatio > file_bytes + 1024)
    return make_error(path.string(), ": file is truncated: ", file_bytes, " gzip bytes cannot hold the ", needed,
                      " bytes ", dims_string(format.dims), " at ", format.bits,
                      " bits need (gzip expands at most ~1032:1); nothing was allocated");

  auto read_into = [&](std::span<std::uint8_t> bytes) {
    return gzip ? read_gzip_exact(path, bytes) : read_plain_exact(path, bytes);
  };
  if (format.bits == 8) {
    RUBBLE_TRY(Volume8 vol, Volume8::create(format.dims, format.spacing, limits));
    if (auto ok = read_into(vol.mutable_data()); !ok) return ok.error();
    return ScalarVolume(std::move(vol));
  }
  RUBBLE_TRY(Volume16 vol, Volume16::create(format.dims, format.spacing, limits));
  auto words = vol.mutable_data();
  if (auto ok = read_into(std::span(reinterpret_cast<std::uint8_t*>(words.data()), words.size_bytes())); !ok)
    return ok.error();
  if (!host_is(format.endian))
    for (auto& w : words) w = static_cast<std::uint16_t>((w >> 8) | (w << 8));
  return ScalarVolume(std::move(vol));
}

Result<void> save_raw(const std::filesystem::path& path, const ScalarVolume& volume,
                      RawFormat format, bool write_sidecar) {
  format.dims = dims_of(volume);
  format.bits = bit_depth(volume);
  format.spacing = std::visit([](const auto& v) { return v.spacing(); }, volume);
  std::vector<std::uint8_t> bytes = std::visit(
      [&](const auto& v) {
        const auto data = v.data();
        std::vector<std::uint8_t> b(data.size_bytes());
        std::memcpy(b.data(), data.data(), b.size());
        return b;
      },
      volume);
  if (format.bits == 16 && !host_is(format.endian))
    for (std::size_t i = 0; i + 1 < bytes.size(); i += 2) std::swap(bytes[i], bytes[i + 1]);

  if (format.compression == Compression::Gzip) {
    std::filesystem::path tmp = path;
    tmp += ".partial";
    gzFile gz = gzopen(tmp.c_str(), "wb6");
    if (gz == nullptr) return make_error(path.string(), ": cannot create (", std::strerror(errno), ")");
    std::size_t done = 0;
    bool ok = true;
    while (ok && done < bytes.size()) {
      const unsigned chunk = static_cast<unsigned>(std::min<std::size_t>(bytes.size() - done, 1u << 24));
      ok = gzwrite(gz, bytes.data() + done, chunk) == static_cast<int>(chunk);
      done += chunk;
    }
    ok = (gzclose(gz) == Z_OK) && ok;
    if (!ok) return make_error(path.string(), ": write failed (disk full?)");
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) return make_error(path.string(), ": cannot replace the file (", ec.message(), ")");
  } else {
    if (auto ok = write_file_bytes(path, bytes); !ok) return ok.error();
  }
  if (write_sidecar) return write_file_text(raw_sidecar_path(path), raw_sidecar_json(format));
  return success();
}

}  // namespace rubble::voxel

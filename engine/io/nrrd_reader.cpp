// NRRD reader (attached / detached headers, raw / gzip encodings) and attached-header writer.
#include "io/nrrd_reader.h"

#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <vector>

#include "core/error.h"
#include "io/orientation.h"
#include "io/raw_reader.h"

namespace voxlab::io {

namespace {

/// Sample types a NRRD file may hold.
enum class Src { i8, u8, i16, u16, i32, u32, i64, u64, f32, f64 };

size_t srcBytes(Src s) {
  switch (s) {
    case Src::i8:
    case Src::u8: return 1;
    case Src::i16:
    case Src::u16: return 2;
    case Src::i32:
    case Src::u32:
    case Src::f32: return 4;
    case Src::i64:
    case Src::u64:
    case Src::f64: return 8;
  }
  return 0;
}

const char* srcName(Src s) {
  switch (s) {
    case Src::i8: return "int8";
    case Src::u8: return "uint8";
    case Src::i16: return "int16";
    case Src::u16: return "uint16";
    case Src::i32: return "int32";
    case Src::u32: return "uint32";
    case Src::i64: return "int64";
    case Src::u64: return "uint64";
    case Src::f32: return "float";
    case Src::f64: return "double";
  }
  return "?";
}

/// Detached headers name at most this many data files (a slice stack of 100,000 slices).
constexpr size_t kMaxDataFiles = 100000;
/// Largest expansion of a deflate stream (RFC 1951: 258 bytes from 2 bits), plus slack for the
/// gzip header and trailer: a compressed file of m bytes cannot hold more than this times m.
constexpr int64_t kMaxDeflateRatio = 1032;

std::string num(double v) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip representation
  return std::string(buf, r.ptr);
}

/// A whole number held in a double (counts that may exceed int64), without an exponent.
std::string wholeNumber(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.0f", v);
  return buf;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

std::string trim(const std::string& s) {
  size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

std::vector<std::string> splitWs(const std::string& s) {
  std::istringstream is(s);
  std::vector<std::string> out;
  for (std::string t; is >> t;) out.push_back(t);
  return out;
}

std::optional<Src> parseNrrdType(const std::string& raw) {
  // Collapse internal whitespace: "unsigned  short" == "unsigned short".
  std::string t;
  for (const auto& w : splitWs(lower(raw))) t += (t.empty() ? "" : " ") + w;
  static const std::pair<const char*, Src> table[] = {
      {"signed char", Src::i8},
      {"int8", Src::i8},
      {"int8_t", Src::i8},
      {"uchar", Src::u8},
      {"unsigned char", Src::u8},
      {"uint8", Src::u8},
      {"uint8_t", Src::u8},
      {"short", Src::i16},
      {"short int", Src::i16},
      {"signed short", Src::i16},
      {"signed short int", Src::i16},
      {"int16", Src::i16},
      {"int16_t", Src::i16},
      {"ushort", Src::u16},
      {"unsigned short", Src::u16},
      {"unsigned short int", Src::u16},
      {"uint16", Src::u16},
      {"uint16_t", Src::u16},
      {"int", Src::i32},
      {"signed int", Src::i32},
      {"int32", Src::i32},
      {"int32_t", Src::i32},
      {"uint", Src::u32},
      {"unsigned int", Src::u32},
      {"uint32", Src::u32},
      {"uint32_t", Src::u32},
      {"longlong", Src::i64},
      {"long long", Src::i64},
      {"long long int", Src::i64},
      {"signed long long", Src::i64},
      {"signed long long int", Src::i64},
      {"int64", Src::i64},
      {"int64_t", Src::i64},
      {"ulonglong", Src::u64},
      {"unsigned long long", Src::u64},
      {"unsigned long long int", Src::u64},
      {"uint64", Src::u64},
      {"uint64_t", Src::u64},
      {"float", Src::f32},
      {"double", Src::f64},
  };
  for (const auto& [name, src] : table)
    if (t == name) return src;
  return std::nullopt;
}

bool parseInt(const std::string& s, int64_t& out) {
  const char* b = s.data();
  const char* e = s.data() + s.size();
  if (b != e && *b == '+') ++b;
  auto r = std::from_chars(b, e, out);
  return r.ec == std::errc() && r.ptr == e;
}

bool parseDouble(const std::string& s, double& out) {
  const std::string t = lower(s);
  if (t == "nan") {
    out = std::nan("");
    return true;
  }
  char* end = nullptr;
  errno = 0;
  out = std::strtod(s.c_str(), &end);
  return end && end != s.c_str() && *end == '\0' && errno == 0;
}

/// Parses "(a,b,c)" into a vector; "none" gives nullopt.
std::optional<Vec3> parseVector(const std::string& file, const std::string& tok) {
  if (lower(tok) == "none") return std::nullopt;
  if (tok.size() < 2 || tok.front() != '(' || tok.back() != ')')
    throw InputError(file + ": cannot parse NRRD vector '" + tok + "' (expected (x,y,z))");
  std::vector<double> comps;
  std::string inner = tok.substr(1, tok.size() - 2);
  std::stringstream ss(inner);
  for (std::string c; std::getline(ss, c, ',');) {
    double v = 0;
    if (!parseDouble(trim(c), v))
      throw InputError(file + ": cannot parse NRRD vector '" + tok + "' (expected (x,y,z))");
    comps.push_back(v);
  }
  if (comps.size() != 3)
    throw InputError(file + ": NRRD vector '" + tok + "' has " + std::to_string(comps.size()) +
                     " components, expected 3");
  return Vec3(comps[0], comps[1], comps[2]);
}

/// Splits "space directions" into its parenthesised vectors (tolerating spaces inside them).
std::vector<std::string> splitVectors(const std::string& desc) {
  std::vector<std::string> out;
  std::string cur;
  int depth = 0;
  for (char c : desc) {
    if (c == '(') ++depth;
    if (c == ')') --depth;
    if (std::isspace(static_cast<unsigned char>(c)) && depth == 0) {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else if (!std::isspace(static_cast<unsigned char>(c))) {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

std::string resolveRelative(const std::string& header, const std::string& name) {
  namespace fs = std::filesystem;
  fs::path p(name);
  if (p.is_absolute()) return name;
  fs::path dir = fs::path(header).parent_path();
  if (dir.empty()) return name;
  return (dir / p).string();
}

/// The anatomical frame of a `space` field; spaces without one keep their coordinates.
WorldSpace parseSpace(const std::string& file, const std::string& desc) {
  const std::string d = lower(desc);
  if (d == "right-anterior-superior" || d == "ras") return WorldSpace::RAS;
  if (d == "left-anterior-superior" || d == "las") return WorldSpace::LAS;
  if (d == "left-posterior-superior" || d == "lps") return WorldSpace::LPS;
  if (d == "scanner-xyz" || d == "3d-right-handed" || d == "3d-left-handed") return WorldSpace::Unlabelled;
  throw InputError(file + ": NRRD space '" + desc +
                   "' is not supported (supported: right-anterior-superior, left-anterior-superior, "
                   "left-posterior-superior, scanner-xyz, 3D-right-handed, 3D-left-handed)");
}

struct NrrdHeader {
  std::string file;
  std::optional<Src> type;
  int64_t dimension = -1;
  std::vector<int64_t> sizes;
  std::optional<bool> big_endian;
  std::string encoding;                           // as written
  std::optional<std::array<Vec3, 3>> directions;  // space directions, one vector per axis
  std::optional<Vec3> spacings;                   // signed: a negative spacing runs toward -x
  Vec3 origin{0, 0, 0};
  WorldSpace space = WorldSpace::Unlabelled;
  int64_t byte_skip = 0, line_skip = 0;
  bool detached = false;
  std::vector<std::string> data_files;  // resolved paths (detached only)
  int64_t subdim = -1;                  // from the data file field, -1 if not given
  int64_t data_offset = 0;              // attached: first byte after the blank line
};

void parseField(NrrdHeader& h, const std::string& field, const std::string& desc, std::istream& in, int64_t& line_no) {
  const std::string& f = h.file;
  if (field == "type") {
    h.type = parseNrrdType(desc);
    if (!h.type)
      throw InputError(f + ": unsupported NRRD type '" + desc +
                       "' (supported: uchar, short, ushort, float, and signed char, int, uint, "
                       "long long, unsigned long long, double converted to float)");
  } else if (field == "dimension") {
    if (!parseInt(desc, h.dimension)) throw InputError(f + ": cannot parse NRRD dimension '" + desc + "'");
  } else if (field == "sizes") {
    h.sizes.clear();
    for (const auto& t : splitWs(desc)) {
      int64_t v = 0;
      if (!parseInt(t, v) || v <= 0)
        throw InputError(f + ": cannot parse NRRD sizes '" + desc + "' (expected positive integers)");
      h.sizes.push_back(v);
    }
  } else if (field == "endian") {
    const std::string e = lower(desc);
    if (e == "little") h.big_endian = false;
    else if (e == "big") h.big_endian = true;
    else throw InputError(f + ": unknown NRRD endian '" + desc + "' (expected little or big)");
  } else if (field == "encoding") {
    h.encoding = desc;
  } else if (field == "spacings") {
    const auto toks = splitWs(desc);
    Vec3 s{1, 1, 1};
    for (size_t i = 0; i < toks.size() && i < 3; ++i) {
      double v = 0;
      if (!parseDouble(toks[i], v)) throw InputError(f + ": cannot parse NRRD spacings '" + desc + "'");
      if (!std::isfinite(v) || v == 0)
        throw InputError(f + ": line " + std::to_string(line_no) + ": NRRD spacings '" + desc + "': axis " +
                         std::to_string(i) + " spacing is " + toks[i] + ", expected a finite non-zero number");
      s[int(i)] = v;
    }
    h.spacings = s;
  } else if (field == "space directions") {
    const auto toks = splitVectors(desc);
    std::array<Vec3, 3> dirs{Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};
    int axis = 0;
    for (const auto& t : toks) {
      auto v = parseVector(f, t);
      if (axis < 3 && v) {
        const double len = length(*v);
        if (!std::isfinite(len) || len == 0)
          throw InputError(f + ": line " + std::to_string(line_no) + ": NRRD space directions: axis " +
                           std::to_string(axis) + " vector " + t + " has length " + std::to_string(len) +
                           ", expected a finite non-zero vector");
        dirs[size_t(axis)] = *v;
      }
      ++axis;
    }
    h.directions = dirs;
  } else if (field == "space") {
    h.space = parseSpace(f, desc);
  } else if (field == "space origin") {
    auto v = parseVector(f, trim(desc));
    if (v) h.origin = *v;
  } else if (field == "byte skip") {
    if (!parseInt(desc, h.byte_skip) || h.byte_skip < -1)
      throw InputError(f + ": cannot parse NRRD byte skip '" + desc + "' (expected -1 or a byte count)");
  } else if (field == "line skip") {
    if (!parseInt(desc, h.line_skip) || h.line_skip < 0)
      throw InputError(f + ": cannot parse NRRD line skip '" + desc + "' (expected a line count)");
  } else if (field == "data file" || field == "datafile") {
    h.detached = true;
    h.data_files.clear();
    const auto toks = splitWs(desc);
    if (toks.empty()) throw InputError(f + ": empty NRRD 'data file' field");
    if (toks[0] == "LIST") {
      if (toks.size() >= 2 && !parseInt(toks[1], h.subdim))
        throw InputError(f + ": cannot parse 'data file: " + desc + "' (expected LIST [subdim])");
      // The rest of the header lists one data file per line.
      for (std::string line; std::getline(in, line);) {
        ++line_no;
        const std::string name = trim(line);
        if (!name.empty()) h.data_files.push_back(resolveRelative(f, name));
        if (h.data_files.size() > kMaxDataFiles)
          throw InputError(f + ": 'data file: LIST' names more than " + std::to_string(kMaxDataFiles) + " files");
      }
      if (h.data_files.empty()) throw InputError(f + ": 'data file: LIST' is not followed by any file names");
      return;
    }
    int64_t lo = 0, hi = 0, step = 0;
    if (toks.size() >= 4 && toks[0].find('%') != std::string::npos && parseInt(toks[1], lo) && parseInt(toks[2], hi) &&
        parseInt(toks[3], step)) {
      if (toks.size() >= 5 && !parseInt(toks[4], h.subdim))
        throw InputError(f + ": cannot parse 'data file: " + desc + "' (expected fmt min max step [subdim])");
      if (step == 0 || (step > 0 && hi < lo) || (step < 0 && hi > lo))
        throw InputError(f + ": 'data file: " + desc + "' describes no files (min " + std::to_string(lo) + ", max " +
                         std::to_string(hi) + ", step " + std::to_string(step) + ")");
      // The file count is known up front (and bounded) so the loop below cannot run away.
      const double count = std::floor((double(hi) - double(lo)) / double(step)) + 1;
      if (count > double(kMaxDataFiles))
        throw InputError(f + ": 'data file: " + desc + "' names " + wholeNumber(count) + " files, more than " +
                         std::to_string(kMaxDataFiles));
      for (int64_t n = 0; n < int64_t(count); ++n)
        h.data_files.push_back(resolveRelative(f, expandSlicePattern(toks[0], lo + n * step)));
      return;
    }
    h.data_files.push_back(resolveRelative(f, desc));
  }
  // Other fields (content, kinds, centers, labels, units, space dimension, axis mins,
  // measurement frame, ...) do not affect the samples and are ignored.
}

NrrdHeader parseHeader(const std::string& path) {
  detail::fileSizeOrThrow(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open (" + std::strerror(errno) + ")");
  NrrdHeader h;
  h.file = path;

  char magic[8] = {};
  in.read(magic, 8);
  if (in.gcount() < 8 || std::strncmp(magic, "NRRD000", 7) != 0 || magic[7] < '1' || magic[7] > '9')
    throw InputError(path + ": not a NRRD file (expected the magic 'NRRD0004' on the first line)");
  std::string rest;
  std::getline(in, rest);  // remainder of the magic line
  int64_t offset = 8 + int64_t(rest.size()) + 1;

  int64_t line_no = 1;
  bool blank_seen = false;
  std::set<std::string> seen;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    offset += int64_t(line.size()) + (in.eof() ? 0 : 1);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) {
      blank_seen = true;
      break;
    }
    if (line[0] == '#') continue;
    const size_t kv = line.find(":=");
    size_t colon = line.find(": ");
    if (colon == std::string::npos && line.back() == ':') colon = line.size() - 1;
    if (kv != std::string::npos && (colon == std::string::npos || kv < colon)) continue;  // key:=value
    if (colon == std::string::npos)
      throw InputError(path + ": line " + std::to_string(line_no) + ": cannot parse NRRD header line '" +
                       line.substr(0, 80) + "' (expected 'field: value')");
    const std::string field = lower(trim(line.substr(0, colon)));
    const std::string desc = colon + 2 <= line.size() ? trim(line.substr(colon + 2)) : std::string();
    // A field given twice is an error in the NRRD format (teem refuses it): taking the last one
    // silently would be a guess, and each repeated 'data file' list would be expanded again.
    if (!seen.insert(field == "datafile" ? "data file" : field).second)
      throw InputError(path + ": line " + std::to_string(line_no) + ": NRRD field '" + field.substr(0, 40) +
                       "' given twice");
    parseField(h, field, desc, in, line_no);
  }
  h.data_offset = offset;

  // Validate.
  if (!h.type) throw InputError(path + ": missing required NRRD field 'type'");
  if (h.dimension < 0) throw InputError(path + ": missing required NRRD field 'dimension'");
  if (h.dimension != 3)
    throw InputError(path + ": NRRD dimension " + std::to_string(h.dimension) +
                     " is not supported (only 3D volumes, dimension: 3)");
  if (h.sizes.empty()) throw InputError(path + ": missing required NRRD field 'sizes'");
  if (h.sizes.size() != 3)
    throw InputError(path + ": NRRD sizes has " + std::to_string(h.sizes.size()) +
                     " values, expected 3 for dimension: 3");
  if (h.encoding.empty()) throw InputError(path + ": missing required NRRD field 'encoding'");
  const std::string enc = lower(h.encoding);
  if (enc != "raw" && enc != "gzip" && enc != "gz")
    throw InputError(path + ": unsupported NRRD encoding '" + h.encoding + "' (supported: raw, gzip)");
  if (srcBytes(*h.type) > 1 && !h.big_endian)
    throw InputError(path + ": missing NRRD field 'endian' (required for " + srcName(*h.type) + " data)");
  if (!h.detached && !blank_seen)
    throw InputError(path +
                     ": NRRD header has no 'data file' field and no data after it "
                     "(attached data must follow a blank line)");
  if (h.byte_skip == -1 && enc != "raw") throw InputError(path + ": 'byte skip: -1' is only allowed with raw encoding");
  // Overflow-safe size of the samples and of the volume made from them (converted types become
  // float), checked against the memory limit before any file is opened for data.
  checkedVolumeBytes(h.sizes[0], h.sizes[1], h.sizes[2], srcBytes(*h.type), path);
  checkedVolumeBytes(h.sizes[0], h.sizes[1], h.sizes[2], sizeof(float), path);
  return h;
}

/// Offset of the first byte after skipping `lines` newline-terminated lines from `start`.
int64_t skipLines(const std::string& file, int64_t start, int64_t lines) {
  if (lines == 0) return start;
  std::ifstream in(file, std::ios::binary);
  in.seekg(start);
  int64_t pos = start;
  for (int64_t l = 0; l < lines; ++l) {
    std::string dummy;
    if (!std::getline(in, dummy))
      throw InputError(file + ": 'line skip: " + std::to_string(lines) + "' goes past the end of the file");
    pos += int64_t(dummy.size()) + 1;
  }
  return pos;
}

/// Streaming gzip (or zlib) decompression of a file from a byte offset.
class Inflater {
 public:
  Inflater(const std::string& path, int64_t offset) : path_(path), file_(std::fopen(path.c_str(), "rb"), &std::fclose) {
    if (!file_) throw InputError(path + ": cannot open (" + std::strerror(errno) + ")");
    if (offset > 0 && std::fseek(file_.get(), long(offset), SEEK_SET) != 0)
      throw InputError(path + ": cannot seek to byte " + std::to_string(offset));
    std::memset(&zs_, 0, sizeof zs_);
    // 32 + MAX_WBITS: automatic gzip / zlib header detection (16 + MAX_WBITS would accept gzip only).
    if (inflateInit2(&zs_, 32 + MAX_WBITS) != Z_OK) throw InputError(path + ": zlib initialisation failed");
    buf_.resize(1 << 18);
  }
  ~Inflater() { inflateEnd(&zs_); }
  Inflater(const Inflater&) = delete;
  Inflater& operator=(const Inflater&) = delete;

  /// Decompresses up to n bytes into dst (nullptr: discard); returns the count produced, less
  /// than n only at the end of the data.
  size_t read(unsigned char* dst, size_t n) {
    size_t produced = 0;
    std::vector<unsigned char> scratch;
    while (produced < n && !done_) {
      const size_t want = std::min<size_t>(n - produced, size_t(1) << 30);
      if (!dst) scratch.resize(std::min<size_t>(want, buf_.size()));
      const size_t chunk = dst ? want : scratch.size();
      zs_.next_out = dst ? dst + produced : scratch.data();
      zs_.avail_out = uInt(chunk);
      while (zs_.avail_out > 0 && !done_) {
        if (zs_.avail_in == 0 && !refill()) {
          done_ = true;  // truncated stream: the caller reports the short count
          break;
        }
        const int r = inflate(&zs_, Z_NO_FLUSH);
        if (r == Z_STREAM_END) {
          // Another gzip member may follow (concatenated .gz); anything else ends the data.
          if (zs_.avail_in == 0) refill();
          if (zs_.avail_in >= 2 && zs_.next_in[0] == 0x1f && zs_.next_in[1] == 0x8b) inflateReset(&zs_);
          else done_ = true;
        } else if (r != Z_OK && r != Z_BUF_ERROR) {
          throw InputError(path_ + ": corrupt gzip data (zlib: " + (zs_.msg ? zs_.msg : "error " + std::to_string(r)) +
                           ")");
        }
      }
      produced += chunk - zs_.avail_out;
    }
    return produced;
  }

  /// Decompresses and discards everything left; returns the byte count.
  int64_t drain() {
    int64_t total = 0;
    while (!done_) total += int64_t(read(nullptr, size_t(1) << 20));
    return total;
  }

 private:
  bool refill() {
    const size_t got = std::fread(buf_.data(), 1, buf_.size(), file_.get());
    zs_.next_in = buf_.data();
    zs_.avail_in = uInt(got);
    return got > 0;
  }

  std::string path_;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file_;
  z_stream zs_;
  std::vector<unsigned char> buf_;
  bool done_ = false;
};

std::string fileDims(const NrrdHeader& h, int64_t voxels_per_file) {
  const int64_t nx = h.sizes[0], ny = h.sizes[1], nz = h.sizes[2];
  if (voxels_per_file == nx * ny * nz) return detail::dimsText(nx, ny, nz, true);
  if (voxels_per_file % (nx * ny) == 0) {
    const int64_t m = voxels_per_file / (nx * ny);
    return detail::dimsText(nx, ny, m, m != 1);
  }
  if (voxels_per_file % nx == 0) return std::to_string(nx) + "×" + std::to_string(voxels_per_file / nx);
  return std::to_string(voxels_per_file) + " voxels of";
}

/// Where the samples of every data file start, checked against the files before any allocation.
struct SamplePlan {
  std::vector<std::string> files;
  std::vector<int64_t> offsets;
  int64_t per_file_bytes = 0;
  std::string dims;
  bool gz = false;
};

/// Checks every data file against the header (raw: exact sizes; gzip: the file can hold the
/// samples at deflate's largest ratio) and returns where each file's samples start.
SamplePlan planSamples(const NrrdHeader& h) {
  const int64_t total_voxels = h.sizes[0] * h.sizes[1] * h.sizes[2];
  const std::vector<std::string> files = h.detached ? h.data_files : std::vector<std::string>{h.file};
  const int64_t nfiles = int64_t(files.size());
  if (total_voxels % nfiles != 0)
    throw InputError(h.file + ": " + std::to_string(nfiles) + " data files cannot split the " +
                     detail::dimsText(h.sizes[0], h.sizes[1], h.sizes[2], true) + " volume evenly");
  const int64_t per_file_voxels = total_voxels / nfiles;
  if (h.subdim >= 1 && h.subdim <= 3) {
    int64_t sub = 1;
    for (int64_t a = 0; a < h.subdim; ++a) sub *= h.sizes[size_t(a)];
    if (sub != per_file_voxels)
      throw InputError(h.file + ": " + std::to_string(nfiles) + " data files of subdimension " +
                       std::to_string(h.subdim) + " do not match sizes " +
                       detail::dimsText(h.sizes[0], h.sizes[1], h.sizes[2], true));
  }
  const int64_t per_file_bytes = per_file_voxels * int64_t(srcBytes(*h.type));
  const std::string dims = fileDims(h, per_file_voxels);
  const char* tname = srcName(*h.type);
  const bool gz = lower(h.encoding) != "raw";
  const int64_t base = h.detached ? 0 : h.data_offset;

  // Check every file before reading any.
  std::vector<int64_t> offsets(files.size());
  for (size_t f = 0; f < files.size(); ++f) {
    const int64_t size = detail::fileSizeOrThrow(files[f]);
    int64_t off = skipLines(files[f], base, h.line_skip);
    if (gz) {
      const double wanted = double(std::max<int64_t>(h.byte_skip, 0)) + double(per_file_bytes);
      const int64_t compressed = std::max<int64_t>(size - off, 0);
      if (wanted > double(compressed) * double(kMaxDeflateRatio))
        throw InputError(files[f] + ": expected " + wholeNumber(wanted) + " bytes for " + dims + ' ' + tname +
                         " after gzip decompression, but " + std::to_string(compressed) +
                         " compressed bytes can hold at most " + std::to_string(compressed * kMaxDeflateRatio));
      offsets[f] = off;
      continue;
    }
    if (h.byte_skip == -1) {
      off = size - per_file_bytes;
      if (off < base)
        throw InputError(detail::sizeMismatchMessage(files[f], base + per_file_bytes, dims, tname, base, size));
    } else if (h.byte_skip > size) {
      throw InputError(files[f] + ": 'byte skip: " + std::to_string(h.byte_skip) + "' goes past the end of the file (" +
                       std::to_string(size) + " bytes)");
    } else {
      off += h.byte_skip;
    }
    if (size != off + per_file_bytes)
      throw InputError(detail::sizeMismatchMessage(files[f], off + per_file_bytes, dims, tname, off, size));
    offsets[f] = off;
  }
  return {files, offsets, per_file_bytes, dims, gz};
}

/// Reads the samples of all data files into `dst` (file byte order, source type).
void readSamples(const NrrdHeader& h, const SamplePlan& plan, unsigned char* dst) {
  const auto& files = plan.files;
  const auto& offsets = plan.offsets;
  const int64_t per_file_bytes = plan.per_file_bytes;
  const std::string& dims = plan.dims;
  const bool gz = plan.gz;
  const char* tname = srcName(*h.type);
  for (size_t f = 0; f < files.size(); ++f) {
    unsigned char* out = dst + f * size_t(per_file_bytes);
    if (!gz) {
      detail::readFileBytes(files[f], offsets[f], out, size_t(per_file_bytes));
      continue;
    }
    Inflater inf(files[f], offsets[f]);
    const int64_t skipped = h.byte_skip > 0 ? int64_t(inf.read(nullptr, size_t(h.byte_skip))) : 0;
    const int64_t got = int64_t(inf.read(out, size_t(per_file_bytes)));
    const int64_t extra = inf.drain();
    if (skipped != h.byte_skip || got != per_file_bytes || extra != 0) {
      std::ostringstream os;
      os << files[f] << ": expected " << h.byte_skip + per_file_bytes << " bytes for " << dims << ' ' << tname;
      if (h.byte_skip > 0) os << " (+" << h.byte_skip << " skipped bytes)";
      os << " after gzip decompression, found " << skipped + got + extra;
      throw InputError(os.str());
    }
  }
}

template <class S>
void convertToFloat(const unsigned char* src, float* dst, size_t n) {
  for (size_t i = 0; i < n; ++i) {
    S v;
    std::memcpy(&v, src + i * sizeof(S), sizeof(S));
    dst[i] = float(v);
  }
}

template <class T>
AnyVolume readDirect(const NrrdHeader& h, const SamplePlan& plan) {
  Volume<T> vol(h.sizes[0], h.sizes[1], h.sizes[2]);
  readSamples(h, plan, reinterpret_cast<unsigned char*>(vol.data()));
  if (sizeof(T) > 1 && *h.big_endian != detail::hostIsBigEndian())
    detail::swapBytesInPlace(vol.data(), vol.size(), sizeof(T));
  return AnyVolume(std::move(vol));
}

AnyVolume readConverted(const NrrdHeader& h, const SamplePlan& plan) {
  Volume<float> vol(h.sizes[0], h.sizes[1], h.sizes[2]);
  const size_t bytes = srcBytes(*h.type);
  std::vector<unsigned char> buf(vol.size() * bytes);
  readSamples(h, plan, buf.data());
  if (bytes > 1 && *h.big_endian != detail::hostIsBigEndian()) detail::swapBytesInPlace(buf.data(), vol.size(), bytes);
  switch (*h.type) {
    case Src::i8: convertToFloat<int8_t>(buf.data(), vol.data(), vol.size()); break;
    case Src::i32: convertToFloat<int32_t>(buf.data(), vol.data(), vol.size()); break;
    case Src::u32: convertToFloat<uint32_t>(buf.data(), vol.data(), vol.size()); break;
    case Src::i64: convertToFloat<int64_t>(buf.data(), vol.data(), vol.size()); break;
    case Src::u64: convertToFloat<uint64_t>(buf.data(), vol.data(), vol.size()); break;
    case Src::f64: convertToFloat<double>(buf.data(), vol.data(), vol.size()); break;
    default: break;  // handled by readDirect
  }
  return AnyVolume(std::move(vol));
}

/// Index-to-world of the file: the space directions (or the signed spacings on the diagonal)
/// and the space origin, converted from the file's space into LPS.
Affine fileAffine(const NrrdHeader& h) {
  Affine a;
  for (int c = 0; c < 3; ++c) {
    const Vec3 d = h.directions
                       ? (*h.directions)[size_t(c)]
                       : Vec3(double(c == 0), double(c == 1), double(c == 2)) * (h.spacings ? (*h.spacings)[c] : 1.0);
    for (int r = 0; r < 3; ++r) a.m[size_t(r)][size_t(c)] = d[r];
  }
  for (int r = 0; r < 3; ++r) a.m[size_t(r)][3] = h.origin[r];
  return toLps(a, h.space);
}

VoxelType loadedType(Src s) {
  switch (s) {
    case Src::u8: return VoxelType::u8;
    case Src::i16: return VoxelType::i16;
    case Src::u16: return VoxelType::u16;
    default: return VoxelType::f32;
  }
}

}  // namespace

VolumeHeader probeNrrd(const std::string& path) {
  const NrrdHeader h = parseHeader(path);
  const Index3 dims{h.sizes[0], h.sizes[1], h.sizes[2]};
  Orientation o = canonicalOrientation(fileAffine(h), dims, path);
  planSamples(h);  // every data file exists and can hold the samples
  return {dims, srcName(*h.type), loadedType(*h.type), o};
}

AnyVolume readNrrd(const std::string& path, const ReadOptions& opt) {
  const NrrdHeader h = parseHeader(path);
  // The orientation is checked before the samples are read: an oblique file costs no I/O.
  const Orientation o = canonicalOrientation(fileAffine(h), {h.sizes[0], h.sizes[1], h.sizes[2]}, path);
  const SamplePlan plan = planSamples(h);
  AnyVolume vol;
  switch (*h.type) {
    case Src::u8: vol = readDirect<uint8_t>(h, plan); break;
    case Src::i16: vol = readDirect<int16_t>(h, plan); break;
    case Src::u16: vol = readDirect<uint16_t>(h, plan); break;
    case Src::f32: vol = readDirect<float>(h, plan); break;
    default: vol = readConverted(h, plan); break;
  }
  handleNonFinite(vol, opt, path);  // before reordering: the message names the voxel as the file stores it
  return reorient(std::move(vol), o);
}

void writeNrrd(const AnyVolume& vol, const std::string& path, bool gzip) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(path + ": cannot open for writing (" + std::strerror(errno) + ")");
  const VoxelType t = typeOf(vol);
  const char* tname = t == VoxelType::u8    ? "uchar"
                      : t == VoxelType::i16 ? "short"
                      : t == VoxelType::u16 ? "ushort"
                                            : "float";
  const Index3 d = dimsOf(vol);
  const Vec3 s = std::visit([](const auto& v) { return v.spacing(); }, vol);
  const Vec3 o = std::visit([](const auto& v) { return v.origin(); }, vol);
  std::ostringstream hdr;
  hdr << "NRRD0004\n# written by voxlab\n"
      << "type: " << tname << "\ndimension: 3\nspace dimension: 3\n"
      << "sizes: " << d[0] << ' ' << d[1] << ' ' << d[2] << '\n'
      << "space directions: (" << num(s.x) << ",0,0) (0," << num(s.y) << ",0) (0,0," << num(s.z) << ")\n"
      << "space origin: (" << num(o.x) << ',' << num(o.y) << ',' << num(o.z) << ")\n"
      << "endian: " << (detail::hostIsBigEndian() ? "big" : "little") << '\n'
      << "encoding: " << (gzip ? "gzip" : "raw") << "\n\n";
  out << hdr.str();

  const auto* bytes = std::visit([](const auto& v) { return reinterpret_cast<const unsigned char*>(v.data()); }, vol);
  const size_t nbytes = std::visit([](const auto& v) { return v.bytes(); }, vol);
  if (!gzip) {
    out.write(reinterpret_cast<const char*>(bytes), std::streamsize(nbytes));
  } else {
    z_stream zs;
    std::memset(&zs, 0, sizeof zs);
    if (deflateInit2(&zs, Z_DEFAULT_COMPRESSION, Z_DEFLATED, 16 + MAX_WBITS, 8, Z_DEFAULT_STRATEGY) != Z_OK)
      throw InputError(path + ": zlib initialisation failed");
    std::vector<unsigned char> buf(1 << 18);
    size_t pos = 0;
    int r = Z_OK;
    do {
      const size_t in_chunk = std::min<size_t>(nbytes - pos, size_t(1) << 30);
      zs.next_in = const_cast<unsigned char*>(bytes + pos);
      zs.avail_in = uInt(in_chunk);
      pos += in_chunk;
      const int flush = pos == nbytes ? Z_FINISH : Z_NO_FLUSH;
      do {
        zs.next_out = buf.data();
        zs.avail_out = uInt(buf.size());
        r = deflate(&zs, flush);
        out.write(reinterpret_cast<const char*>(buf.data()), std::streamsize(buf.size() - zs.avail_out));
      } while (zs.avail_out == 0);
    } while (pos < nbytes);
    deflateEnd(&zs);
    if (r != Z_STREAM_END) throw InputError(path + ": gzip compression failed");
  }
  if (!out) throw InputError(path + ": write failed");
}

}  // namespace voxlab::io

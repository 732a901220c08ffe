#include "io/volume_io.h"
#include "io/resource_limits.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "io/atomic_file.h"
#include "kernel/errors.h"

namespace whet {

namespace fs = std::filesystem;

namespace {

constexpr double kMaxNodes = 2147483647.0;

std::string read_all(const fs::path& path) {
  check_file_budget(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path.string(), 0, "cannot open the file for reading");
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw IoError(path.string(), 0, "read error");
  return data;
}

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Scalar element types of the binary formats.
enum class Elem { U8, I8, U16, I16, U32, I32, U64, I64, F32, F64 };

int elem_size(Elem e) {
  switch (e) {
    case Elem::U8: case Elem::I8: return 1;
    case Elem::U16: case Elem::I16: return 2;
    case Elem::U32: case Elem::I32: case Elem::F32: return 4;
    default: return 8;
  }
}

// Decodes element `e` at `p` with the given byte order.
double decode(const unsigned char* p, Elem e, bool big_endian) {
  const int n = elem_size(e);
  std::uint64_t u = 0;
  for (int b = 0; b < n; ++b) {
    const std::uint64_t byte = p[big_endian ? b : n - 1 - b];
    u = (u << 8) | byte;
  }
  switch (e) {
    case Elem::U8: return double(std::uint8_t(u));
    case Elem::I8: return double(std::int8_t(std::uint8_t(u)));
    case Elem::U16: return double(std::uint16_t(u));
    case Elem::I16: return double(std::int16_t(std::uint16_t(u)));
    case Elem::U32: return double(std::uint32_t(u));
    case Elem::I32: return double(std::int32_t(std::uint32_t(u)));
    case Elem::U64: return double(u);
    case Elem::I64: return double(std::int64_t(u));
    case Elem::F32: {
      const std::uint32_t w = std::uint32_t(u);
      float f;
      std::memcpy(&f, &w, 4);
      return double(f);
    }
    case Elem::F64: {
      double d;
      std::memcpy(&d, &u, 8);
      return d;
    }
  }
  return 0.0;
}

void append_f64(std::string& out, double v, bool big_endian) {
  std::uint64_t u;
  std::memcpy(&u, &v, 8);
  for (int b = 0; b < 8; ++b) {
    const int shift = big_endian ? 56 - 8 * b : 8 * b;
    out.push_back(char((u >> shift) & 0xff));
  }
}

std::string fmt(double v) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// Checks dims (>= 2 each, total below 2^31) and returns the node count.
std::size_t checked_count(const std::array<int, 3>& dims, const std::string& file, std::int64_t line,
                          std::int64_t offset = -1) {
  double total = 1.0;
  for (int a = 0; a < 3; ++a) {
    if (dims[std::size_t(a)] < 2)
      throw IoError(file, line, "dimension " + std::to_string(a) + " is " + std::to_string(dims[std::size_t(a)]) +
                                    ", need at least 2 nodes per axis", offset);
    total *= double(dims[std::size_t(a)]);
  }
  if (total > kMaxNodes) throw IoError(file, line, "more than 2^31 nodes", offset);
  check_volume_budget(static_cast<std::uint64_t>(total), file);
  return std::size_t(total);
}

// Reads `count` binary elements starting at `offset` of `data` (values x fastest unless
// `c_order`, where the LAST of dims varies fastest, i.e. a[i][j][k] with k fastest).
std::vector<double> decode_block(const std::string& data, std::size_t offset, std::size_t count, Elem e,
                                 bool big_endian, const std::string& file) {
  const std::size_t size = std::size_t(elem_size(e));
  if (data.size() < offset || (data.size() - offset) / size < count)
    throw IoError(file, 0,
                  "the data ends after " + std::to_string((data.size() - std::min(data.size(), offset)) / size) +
                      " of " + std::to_string(count) + " values",
                  std::int64_t(data.size()));
  std::vector<double> v(count);
  const auto* p = reinterpret_cast<const unsigned char*>(data.data()) + offset;
  for (std::size_t n = 0; n < count; ++n) {
    v[n] = decode(p + n * size, e, big_endian);
    if (!std::isfinite(v[n]))
      throw IoError(file, 0, "value " + std::to_string(n) + " is not finite (" + fmt(v[n]) + ")",
                    std::int64_t(offset + n * size));
  }
  return v;
}

// ---------------------------------------------------------------------------------------
// VTK legacy STRUCTURED_POINTS

std::optional<Elem> vtk_type(const std::string& t) {
  const std::string s = lower(t);
  if (s == "unsigned_char" || s == "vtktypeuint8") return Elem::U8;
  if (s == "char" || s == "signed_char" || s == "vtktypeint8") return Elem::I8;
  if (s == "unsigned_short" || s == "vtktypeuint16") return Elem::U16;
  if (s == "short" || s == "vtktypeint16") return Elem::I16;
  if (s == "unsigned_int" || s == "vtktypeuint32") return Elem::U32;
  if (s == "int" || s == "vtktypeint32") return Elem::I32;
  if (s == "unsigned_long" || s == "vtktypeuint64") return Elem::U64;
  if (s == "long" || s == "vtktypeint64") return Elem::I64;
  if (s == "float" || s == "vtktypefloat32") return Elem::F32;
  if (s == "double" || s == "vtktypefloat64") return Elem::F64;
  return std::nullopt;
}

class VtkReader {
 public:
  VtkReader(std::string data, std::string file) : data_(std::move(data)), file_(std::move(file)) {}

  ScalarGrid read() {
    const std::string magic = next_line();
    if (magic.rfind("# vtk DataFile Version", 0) != 0)
      fail("not a VTK legacy file: the first line must start with '# vtk DataFile Version'");
    next_line();  // title
    const std::string enc = lower(trim(next_line()));
    if (enc != "ascii" && enc != "binary") fail("expected ASCII or BINARY, found '" + enc + "'");
    const bool binary = enc == "binary";
    std::optional<std::array<int, 3>> dims;
    std::optional<Vec3> spacing, origin;
    bool dataset = false, cell_data = false;
    std::size_t declared = 0;
    std::optional<Elem> type;
    while (!type) {
      if (pos_ >= data_.size()) fail("the file ends before the SCALARS section");
      const std::string raw = next_line();
      std::istringstream ls(raw);
      std::string key;
      if (!(ls >> key)) continue;  // blank line
      key = lower(key);
      if (key == "dataset") {
        std::string kind;
        ls >> kind;
        if (lower(kind) != "structured_points")
          fail("DATASET " + kind + " is not supported (only STRUCTURED_POINTS)");
        dataset = true;
      } else if (key == "dimensions") {
        std::array<int, 3> d{};
        if (!(ls >> d[0] >> d[1] >> d[2])) fail("DIMENSIONS needs three integers");
        dims = d;
      } else if (key == "spacing" || key == "aspect_ratio") {
        Vec3 s;
        if (!(ls >> s[0] >> s[1] >> s[2])) fail("SPACING needs three numbers");
        spacing = s;
      } else if (key == "origin") {
        Vec3 o;
        if (!(ls >> o[0] >> o[1] >> o[2])) fail("ORIGIN needs three numbers");
        origin = o;
      } else if (key == "point_data" || key == "cell_data") {
        long long n = -1;
        if (!(ls >> n) || n < 0) fail(key + " needs a non-negative count");
        cell_data = key == "cell_data";
        declared = std::size_t(n);
      } else if (key == "scalars") {
        std::string name, tname;
        int comps = 1;
        if (!(ls >> name >> tname)) fail("SCALARS needs a name and a type");
        if (ls >> comps && comps != 1) fail("SCALARS with " + std::to_string(comps) + " components (need 1)");
        type = vtk_type(tname);
        if (!type) fail("unsupported SCALARS type '" + tname + "'");
        // LOOKUP_TABLE line (required by the format; tolerated when missing).
        const std::size_t save_pos = pos_;
        const std::int64_t save_line = line_;
        std::istringstream lt(next_line());
        std::string k2;
        if (!(lt >> k2) || lower(k2) != "lookup_table") {
          pos_ = save_pos;
          line_ = save_line;
        }
      } else if (key == "field" || key == "vectors" || key == "normals" || key == "color_scalars") {
        fail(key + " data is not supported before SCALARS (one scalar array is read)");
      } else {
        fail("unexpected keyword '" + key + "'");
      }
    }
    if (!dataset) fail("missing DATASET STRUCTURED_POINTS");
    if (!dims) fail("missing DIMENSIONS");
    if (!spacing) spacing = Vec3::Ones();
    if (!origin) origin = Vec3::Zero();
    const std::int64_t header_line = line_;
    const std::size_t nodes = checked_count(*dims, file_, header_line);
    const Vec3 s = *spacing;
    if (!(s.minCoeff() > 0) || !s.allFinite()) fail("SPACING must be positive");
    if (std::abs(s[1] - s[0]) > 1e-9 * s[0] || std::abs(s[2] - s[0]) > 1e-9 * s[0])
      fail("anisotropic SPACING " + fmt(s[0]) + " " + fmt(s[1]) + " " + fmt(s[2]) +
           " is not supported (the grid must be cubic)");
    ScalarGrid g;
    g.spec.origin = *origin;
    g.spec.spacing = s[0];
    g.spec.dims = *dims;
    std::size_t count = nodes;
    if (cell_data) {
      for (int a = 0; a < 3; ++a) g.spec.dims[std::size_t(a)] -= 1;
      g.spec.origin += 0.5 * s;
      count = checked_count(g.spec.dims, file_, header_line);
    }
    if (declared != count)
      fail(std::string(cell_data ? "CELL_DATA " : "POINT_DATA ") + std::to_string(declared) +
           " does not match the DIMENSIONS (" + std::to_string(count) + " values expected)");
    if (binary) {
      g.values = decode_block(data_, pos_, count, *type, true, file_);
    } else {
      g.values = read_ascii(count);
    }
    return g;
  }

 private:
  [[noreturn]] void fail(const std::string& msg) const { throw IoError(file_, line_, msg); }

  static std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos) return "";
    return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
  }

  // The next line without its end-of-line; line_ becomes its 1-based number.
  std::string next_line() {
    if (pos_ >= data_.size()) {
      ++line_;
      fail("unexpected end of file");
    }
    const std::size_t e = data_.find('\n', pos_);
    const std::size_t end = e == std::string::npos ? data_.size() : e;
    std::string s = data_.substr(pos_, end - pos_);
    if (!s.empty() && s.back() == '\r') s.pop_back();
    pos_ = e == std::string::npos ? data_.size() : e + 1;
    ++line_;
    return s;
  }

  std::vector<double> read_ascii(std::size_t count) {
    std::vector<double> v;
    v.reserve(count);
    std::int64_t line = line_ + 1;
    std::size_t p = pos_;
    const std::size_t n = data_.size();
    while (p < n) {
      const char c = data_[p];
      if (c == '\n') {
        ++line;
        ++p;
        continue;
      }
      if (c == ' ' || c == '\t' || c == '\r') {
        ++p;
        continue;
      }
      std::size_t e = p;
      while (e < n && !std::isspace(static_cast<unsigned char>(data_[e]))) ++e;
      const std::string_view tok(data_.data() + p, e - p);
      if (v.size() == count) {
        // Another section may follow the array; more numbers may not.
        if (std::isalpha(static_cast<unsigned char>(tok[0])) && lower(std::string(tok)) != "nan" &&
            lower(std::string(tok)) != "inf")
          break;
        throw IoError(file_, line, "more values than the " + std::to_string(count) + " the DIMENSIONS say");
      }
      double x = 0.0;
      const std::string t(tok);
      char* endp = nullptr;
      x = std::strtod(t.c_str(), &endp);
      if (endp != t.c_str() + t.size()) throw IoError(file_, line, "'" + t + "' is not a number");
      if (!std::isfinite(x))
        throw IoError(file_, line, "value " + std::to_string(v.size()) + " is not finite (" + t + ")");
      v.push_back(x);
      p = e;
    }
    if (v.size() != count)
      throw IoError(file_, line, "the file ends after " + std::to_string(v.size()) + " of " +
                                     std::to_string(count) + " values");
    return v;
  }

  std::string data_;
  std::string file_;
  std::size_t pos_ = 0;
  std::int64_t line_ = 0;
};

std::string format_vtk(const ScalarGrid& g, bool binary) {
  std::ostringstream h;
  h << "# vtk DataFile Version 3.0\nwhetstone volume\n" << (binary ? "BINARY" : "ASCII") << "\n"
    << "DATASET STRUCTURED_POINTS\nDIMENSIONS " << g.spec.dims[0] << ' ' << g.spec.dims[1] << ' '
    << g.spec.dims[2] << "\nORIGIN " << fmt(g.spec.origin[0]) << ' ' << fmt(g.spec.origin[1]) << ' '
    << fmt(g.spec.origin[2]) << "\nSPACING " << fmt(g.spec.spacing) << ' ' << fmt(g.spec.spacing) << ' '
    << fmt(g.spec.spacing) << "\nPOINT_DATA " << g.values.size() << "\nSCALARS values double 1\nLOOKUP_TABLE default\n";
  std::string out = h.str();
  if (binary) {
    out.reserve(out.size() + 8 * g.values.size() + 1);
    for (double v : g.values) append_f64(out, v, true);
    out.push_back('\n');
  } else {
    for (std::size_t n = 0; n < g.values.size(); ++n) {
      out += fmt(g.values[n]);
      out.push_back((n + 1) % 8 == 0 || n + 1 == g.values.size() ? '\n' : ' ');
    }
  }
  return out;
}

// ---------------------------------------------------------------------------------------
// NumPy .npy

struct NpyHeader {
  Elem elem = Elem::F64;
  bool big_endian = false;
  bool fortran = false;
  std::vector<long long> shape;
  std::size_t data_offset = 0;
};

NpyHeader parse_npy_header(const std::string& d, const std::string& file) {
  if (d.size() < 10 || d.compare(0, 6, "\x93NUMPY") != 0) throw IoError(file, 0, "not a .npy file (bad magic)", 0);
  const int major = static_cast<unsigned char>(d[6]);
  std::size_t hlen = 0, hstart = 0;
  if (major == 1) {
    hlen = std::size_t(static_cast<unsigned char>(d[8])) | (std::size_t(static_cast<unsigned char>(d[9])) << 8);
    hstart = 10;
  } else if (major == 2 || major == 3) {
    if (d.size() < 12) throw IoError(file, 0, "truncated .npy header", std::int64_t(d.size()));
    for (int b = 3; b >= 0; --b) hlen = (hlen << 8) | static_cast<unsigned char>(d[std::size_t(8 + b)]);
    hstart = 12;
  } else {
    throw IoError(file, 0, ".npy format version " + std::to_string(major) + " is not supported", 6);
  }
  if (d.size() < hstart + hlen) throw IoError(file, 0, "truncated .npy header", std::int64_t(d.size()));
  const std::string h = d.substr(hstart, hlen);
  NpyHeader r;
  r.data_offset = hstart + hlen;
  auto value_of = [&](const std::string& key) -> std::string {
    const auto k = h.find("'" + key + "'");
    if (k == std::string::npos) throw IoError(file, 0, ".npy header has no '" + key + "'", std::int64_t(hstart));
    const auto colon = h.find(':', k);
    if (colon == std::string::npos) throw IoError(file, 0, ".npy header: no value for '" + key + "'", std::int64_t(hstart + k));
    return h.substr(colon + 1);
  };
  {
    const std::string v = value_of("descr");
    const auto q0 = v.find_first_of("'\"");
    const auto q1 = q0 == std::string::npos ? q0 : v.find(v[q0], q0 + 1);
    if (q1 == std::string::npos) throw IoError(file, 0, ".npy header: 'descr' is not a string", std::int64_t(hstart));
    const std::string descr = v.substr(q0 + 1, q1 - q0 - 1);
    if (descr.size() < 3) throw IoError(file, 0, ".npy dtype '" + descr + "' is not supported", std::int64_t(hstart));
    const char order = descr[0];
    r.big_endian = order == '>';
    const std::string t = descr.substr(1);
    static const std::pair<const char*, Elem> kinds[] = {
        {"f4", Elem::F32}, {"f8", Elem::F64}, {"u1", Elem::U8}, {"i1", Elem::I8}, {"b1", Elem::U8},
        {"u2", Elem::U16}, {"i2", Elem::I16}, {"u4", Elem::U32}, {"i4", Elem::I32}, {"u8", Elem::U64},
        {"i8", Elem::I64}};
    bool found = (order == '<' || order == '>' || order == '|' || order == '=');
    bool known = false;
    for (const auto& [name, e] : kinds)
      if (t == name) {
        r.elem = e;
        known = true;
      }
    if (!found || !known)
      throw IoError(file, 0, ".npy dtype '" + descr + "' is not supported (float32, float64, uint8, int8, "
                             "int16, uint16, int32, uint32, int64, uint64)", std::int64_t(hstart));
  }
  {
    const std::string v = value_of("fortran_order");
    const auto b = v.find_first_not_of(" ");
    // (an all-blank value: b == npos made compare() throw std::out_of_range; fuzz_volume)
    if (b == std::string::npos) throw IoError(file, 0, ".npy header: 'fortran_order' has no value", std::int64_t(hstart));
    if (v.compare(b, 4, "True") == 0) r.fortran = true;
    else if (v.compare(b, 5, "False") == 0) r.fortran = false;
    else throw IoError(file, 0, ".npy header: 'fortran_order' is not True/False", std::int64_t(hstart));
  }
  {
    const std::string v = value_of("shape");
    const auto o = v.find('('), c = v.find(')');
    if (o == std::string::npos || c == std::string::npos || c < o)
      throw IoError(file, 0, ".npy header: 'shape' is not a tuple", std::int64_t(hstart));
    std::string inner = v.substr(o + 1, c - o - 1);
    std::replace(inner.begin(), inner.end(), ',', ' ');
    std::istringstream is(inner);
    long long x;
    while (is >> x) r.shape.push_back(x);
    if (!is.eof()) throw IoError(file, 0, ".npy header: 'shape' has a non-integer entry", std::int64_t(hstart));
  }
  if (r.shape.size() != 3)
    throw IoError(file, 0, ".npy array has " + std::to_string(r.shape.size()) + " dimensions, need 3",
                  std::int64_t(hstart));
  for (long long s : r.shape)
    if (s < 2 || s > (1LL << 31))
      throw IoError(file, 0, ".npy shape entry " + std::to_string(s) + " is out of range (need >= 2)",
                    std::int64_t(hstart));
  return r;
}

// Optional origin/spacing from a JSON object (sidecars); throws IoError naming `file`.
void read_placement(const nlohmann::json& j, GridSpec& spec, const std::string& file) {
  if (j.contains("spacing")) {
    const auto& s = j["spacing"];
    if (s.is_number()) {
      spec.spacing = s.get<double>();
    } else if (s.is_array() && s.size() == 3 && s[0].is_number() && s[1].is_number() && s[2].is_number()) {
      const double a = s[0].get<double>(), b = s[1].get<double>(), c = s[2].get<double>();
      if (std::abs(b - a) > 1e-9 * std::abs(a) || std::abs(c - a) > 1e-9 * std::abs(a))
        throw IoError(file, 0, "field 'spacing': anisotropic spacing is not supported (the grid must be cubic)");
      spec.spacing = a;
    } else {
      throw IoError(file, 0, "field 'spacing' must be a number or an array of three numbers");
    }
    if (!(spec.spacing > 0) || !std::isfinite(spec.spacing))
      throw IoError(file, 0, "field 'spacing' must be positive");
  }
  if (j.contains("origin")) {
    const auto& o = j["origin"];
    if (!o.is_array() || o.size() != 3 || !o[0].is_number() || !o[1].is_number() || !o[2].is_number())
      throw IoError(file, 0, "field 'origin' must be an array of three numbers");
    spec.origin = Vec3(o[0].get<double>(), o[1].get<double>(), o[2].get<double>());
    if (!spec.origin.allFinite()) throw IoError(file, 0, "field 'origin' is not finite");
  }
}

nlohmann::json read_json(const fs::path& path) {
  const std::string text = read_all(path);
  try {
    nlohmann::json j = nlohmann::json::parse(text);
    if (!j.is_object()) throw IoError(path.string(), 1, "the sidecar must be a JSON object");
    return j;
  } catch (const nlohmann::json::parse_error& e) {
    throw IoError(path.string(), 0, std::string("invalid JSON: ") + e.what(), std::int64_t(e.byte));
  } catch (const nlohmann::json::exception& e) {  // out_of_range for 2e4444 (fuzz_volume)
    throw IoError(path.string(), 0, std::string("invalid JSON: ") + e.what());
  }
}

ScalarGrid read_npy(const fs::path& path) {
  const std::string file = path.string();
  const std::string d = read_all(path);
  const NpyHeader h = parse_npy_header(d, file);
  ScalarGrid g;
  g.spec.dims = {int(h.shape[0]), int(h.shape[1]), int(h.shape[2])};
  const std::size_t count = checked_count(g.spec.dims, file, 0, std::int64_t(h.data_offset));
  const std::size_t expect = count * std::size_t(elem_size(h.elem));
  if (d.size() - h.data_offset != expect)
    throw IoError(file, 0, "the data has " + std::to_string(d.size() - h.data_offset) + " bytes, the shape needs " +
                               std::to_string(expect), std::int64_t(h.data_offset));
  const std::vector<double> flat = decode_block(d, h.data_offset, count, h.elem, h.big_endian, file);
  if (h.fortran) {
    g.values = flat;  // a[i, j, k] at i + nx (j + ny k): already x fastest
  } else {
    g.values.resize(count);
    const std::size_t nx = std::size_t(h.shape[0]), ny = std::size_t(h.shape[1]), nz = std::size_t(h.shape[2]);
    for (std::size_t i = 0; i < nx; ++i)
      for (std::size_t j = 0; j < ny; ++j)
        for (std::size_t k = 0; k < nz; ++k) g.values[i + nx * (j + ny * k)] = flat[(i * ny + j) * nz + k];
  }
  fs::path side = path;
  side += ".json";
  if (fs::exists(side)) read_placement(read_json(side), g.spec, side.string());
  return g;
}

std::string format_npy(const ScalarGrid& g) {
  std::string header = "{'descr': '<f8', 'fortran_order': False, 'shape': (" + std::to_string(g.spec.dims[0]) +
                       ", " + std::to_string(g.spec.dims[1]) + ", " + std::to_string(g.spec.dims[2]) + "), }";
  // Pad with spaces so that magic + length + header + '\n' is a multiple of 64.
  while ((10 + header.size() + 1) % 64 != 0) header.push_back(' ');
  header.push_back('\n');
  std::string out = "\x93NUMPY";
  out.push_back('\x01');
  out.push_back('\x00');
  out.push_back(char(header.size() & 0xff));
  out.push_back(char((header.size() >> 8) & 0xff));
  out += header;
  const std::size_t nx = std::size_t(g.spec.dims[0]), ny = std::size_t(g.spec.dims[1]), nz = std::size_t(g.spec.dims[2]);
  out.reserve(out.size() + 8 * g.values.size());
  for (std::size_t i = 0; i < nx; ++i)
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t k = 0; k < nz; ++k) append_f64(out, g.values[i + nx * (j + ny * k)], false);
  return out;
}

// ---------------------------------------------------------------------------------------
// raw + JSON sidecar

std::optional<Elem> raw_type(const std::string& t) {
  const std::string s = lower(t);
  if (s == "float32" || s == "float") return Elem::F32;
  if (s == "float64" || s == "double") return Elem::F64;
  if (s == "uint8") return Elem::U8;
  if (s == "int8") return Elem::I8;
  if (s == "uint16") return Elem::U16;
  if (s == "int16") return Elem::I16;
  if (s == "uint32") return Elem::U32;
  if (s == "int32") return Elem::I32;
  return std::nullopt;
}

ScalarGrid read_raw(const fs::path& given) {
  fs::path side = given, data;
  if (lower(given.extension().string()) == ".raw") {
    side = given;
    side.replace_extension(".json");
    if (!fs::exists(side)) throw IoError(given.string(), 0, "no JSON sidecar " + side.string() + " next to the raw file");
  }
  const std::string sfile = side.string();
  const nlohmann::json j = read_json(side);
  ScalarGrid g;
  if (!j.contains("dims")) throw IoError(sfile, 0, "missing field 'dims' (an array of three node counts)");
  const auto& d = j["dims"];
  if (!d.is_array() || d.size() != 3 || !d[0].is_number_integer() || !d[1].is_number_integer() ||
      !d[2].is_number_integer())
    throw IoError(sfile, 0, "field 'dims' must be an array of three integers");
  for (int a = 0; a < 3; ++a) {
    const long long v = d[std::size_t(a)].get<long long>();
    if (v < 2 || v > (1LL << 31)) throw IoError(sfile, 0, "field 'dims': entry " + std::to_string(a) + " is " +
                                                              std::to_string(v) + ", need at least 2");
    g.spec.dims[std::size_t(a)] = int(v);
  }
  if (!j.contains("type") || !j["type"].is_string()) throw IoError(sfile, 0, "missing string field 'type'");
  const auto elem = raw_type(j["type"].get<std::string>());
  if (!elem)
    throw IoError(sfile, 0, "field 'type': '" + j["type"].get<std::string>() +
                                "' is not one of float32, float64, uint8, int8, uint16, int16, uint32, int32");
  bool big = false;
  if (j.contains("endian")) {
    if (!j["endian"].is_string()) throw IoError(sfile, 0, "field 'endian' must be \"little\" or \"big\"");
    const std::string e = lower(j["endian"].get<std::string>());
    if (e != "little" && e != "big") throw IoError(sfile, 0, "field 'endian' must be \"little\" or \"big\"");
    big = e == "big";
  }
  read_placement(j, g.spec, sfile);
  if (j.contains("file")) {
    if (!j["file"].is_string()) throw IoError(sfile, 0, "field 'file' must be a string");
    data = side.parent_path() / j["file"].get<std::string>();
  } else {
    data = side;
    data.replace_extension(".raw");
  }
  const std::size_t count = checked_count(g.spec.dims, sfile, 0);
  const std::string bytes = read_all(data);
  const std::size_t expect = count * std::size_t(elem_size(*elem));
  if (bytes.size() != expect)
    throw IoError(data.string(), 0, "the file has " + std::to_string(bytes.size()) + " bytes, the sidecar's dims and type need " +
                                       std::to_string(expect), std::int64_t(std::min(bytes.size(), expect)));
  g.values = decode_block(bytes, 0, count, *elem, big, data.string());
  return g;
}

}  // namespace

VolumeFormat volume_format_from_extension(const fs::path& path) {
  const std::string ext = lower(path.extension().string());
  if (ext == ".vtk") return VolumeFormat::Vtk;
  if (ext == ".npy") return VolumeFormat::Npy;
  if (ext == ".raw" || ext == ".json") return VolumeFormat::Raw;
  throw IoError(path.string(), 0, "unknown volume extension '" + ext + "' (expected .vtk, .npy, .raw or .json)");
}

ScalarGrid read_volume(const fs::path& path) {
  const VolumeFormat f = volume_format_from_extension(path);
  ScalarGrid g;
  if (f == VolumeFormat::Vtk) {
    VtkReader r(read_all(path), path.string());
    g = r.read();
  } else if (f == VolumeFormat::Npy) {
    g = read_npy(path);
  } else {
    g = read_raw(path);
  }
  try {
    check_scalar_grid(g, "volume");
  } catch (const InvalidInput& e) {
    throw IoError(path.string(), 0, e.what());
  }
  return g;
}

void write_volume(const fs::path& path, const ScalarGrid& grid, const VolumeWriteOptions& options) {
  check_scalar_grid(grid, "write_volume");
  const VolumeFormat f = volume_format_from_extension(path);
  if (f == VolumeFormat::Vtk) {
    write_file_atomically(path, format_vtk(grid, options.vtk_binary));
    return;
  }
  nlohmann::json placement;
  placement["origin"] = {grid.spec.origin[0], grid.spec.origin[1], grid.spec.origin[2]};
  placement["spacing"] = grid.spec.spacing;
  if (f == VolumeFormat::Npy) {
    write_file_atomically(path, format_npy(grid));
    fs::path side = path;
    side += ".json";
    if (grid.spec.origin != Vec3::Zero() || grid.spec.spacing != 1.0)
      write_file_atomically(side, placement.dump(2) + "\n");
    else if (fs::exists(side))
      fs::remove(side);  // a stale sidecar would move the grid
    return;
  }
  fs::path raw = path, side = path;
  raw.replace_extension(".raw");
  side.replace_extension(".json");
  std::string bytes;
  bytes.reserve(8 * grid.values.size());
  for (double v : grid.values) append_f64(bytes, v, false);
  nlohmann::json j = placement;
  j["dims"] = {grid.spec.dims[0], grid.spec.dims[1], grid.spec.dims[2]};
  j["type"] = "float64";
  j["endian"] = "little";
  j["file"] = raw.filename().string();
  write_file_atomically(raw, bytes);
  write_file_atomically(side, j.dump(2) + "\n");
}

}  // namespace whet

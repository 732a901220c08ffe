// PLY reader and writer: ASCII, binary little endian and binary big endian. Reads the
// `vertex` element's x, y, z and the `face` element's vertex_indices (or vertex_index)
// list; a per-face integer `patch` (or else `material`) property labels the faces;
// `comment whet_patch ID NAME FRONT BACK` header lines name labels and their materials.
#include <cmath>
#include "io/resource_limits.h"
#include <limits>
#include <map>
#include <set>

#include "io/binary_scan.h"
#include "io/mesh_io.h"
#include "io/text_scan.h"
#include "kernel/errors.h"

namespace whet {

using namespace io_detail;

namespace {

enum class Type { I8, U8, I16, U16, I32, U32, F32, F64 };

bool type_from_name(std::string_view s, Type& t) {
  static const std::pair<const char*, Type> table[] = {
      {"char", Type::I8},    {"int8", Type::I8},     {"uchar", Type::U8},   {"uint8", Type::U8},
      {"short", Type::I16},  {"int16", Type::I16},   {"ushort", Type::U16}, {"uint16", Type::U16},
      {"int", Type::I32},    {"int32", Type::I32},   {"uint", Type::U32},   {"uint32", Type::U32},
      {"float", Type::F32},  {"float32", Type::F32}, {"double", Type::F64}, {"float64", Type::F64}};
  for (const auto& [n, ty] : table)
    if (s == n) {
      t = ty;
      return true;
    }
  return false;
}

std::size_t type_size(Type t) {
  switch (t) {
    case Type::I8: case Type::U8: return 1;
    case Type::I16: case Type::U16: return 2;
    case Type::I32: case Type::U32: case Type::F32: return 4;
    case Type::F64: return 8;
  }
  return 1;
}

bool is_integer(Type t) { return t != Type::F32 && t != Type::F64; }

// The range of an integer type, for ASCII values (binary ones cannot leave it).
std::pair<std::int64_t, std::int64_t> integer_range(Type t) {
  switch (t) {
    case Type::I8: return {-128, 127};
    case Type::U8: return {0, 255};
    case Type::I16: return {-32768, 32767};
    case Type::U16: return {0, 65535};
    case Type::I32: return {-2147483648LL, 2147483647LL};
    default: return {0, 4294967295LL};
  }
}

// A colour channel (a uchar property) clamped to [0, 255] (NaN: 0) before the double ->
// uint8 conversion, which is undefined outside that range. ASCII values are range-checked
// by BodyReader::value already (fuzz_ply found "256" for a uchar red: UB); this keeps
// the conversion defined whatever the reader lets through.
std::uint8_t to_channel(double v) {
  if (!(v > 0.0)) return 0;
  if (!(v < 255.0)) return 255;
  return static_cast<std::uint8_t>(v);
}

struct Property {
  std::string name;
  Type type = Type::F32;
  bool list = false;
  Type count_type = Type::U8;
};

struct Element {
  std::string name;
  std::int64_t count = 0;
  std::int64_t header_line = 0;
  std::vector<Property> props;
};

// Reads one scalar of type t from a binary cursor as double.
double read_binary(ByteCursor& c, Type t, const std::string& what) {
  switch (t) {
    case Type::I8: return c.read<std::int8_t>(what);
    case Type::U8: return c.read<std::uint8_t>(what);
    case Type::I16: return c.read<std::int16_t>(what);
    case Type::U16: return c.read<std::uint16_t>(what);
    case Type::I32: return c.read<std::int32_t>(what);
    case Type::U32: return c.read<std::uint32_t>(what);
    case Type::F32: return static_cast<double>(c.read<float>(what));
    case Type::F64: return c.read<double>(what);
  }
  return 0;
}

// Where a value came from, for error messages.
struct Where {
  std::int64_t line = 0;
  std::int64_t byte = -1;
};

// Supplies values of the body, ASCII (one element item per line) or binary.
class BodyReader {
 public:
  BodyReader(std::string_view data, std::size_t start, bool ascii, bool big, const std::string& name)
      : ascii_(ascii), name_(name), lines_(data, start), bytes_(data, start, big, name) {}

  void set_first_line(std::int64_t header_lines) { line_base_ = header_lines; }

  // Starts an item: in ASCII reads its line.
  void begin_item(const Element& e, std::int64_t index) {
    if (!ascii_) return;
    std::string_view line;
    do {
      if (!lines_.next(line))
        throw IoError(name_, line_base_ + lines_.number() + 1,
                      "unexpected end of file: expected " + e.name + " " + std::to_string(index + 1) +
                          " of " + std::to_string(e.count));
      split_tokens(line, tok_);
    } while (tok_.empty());
    next_tok_ = 0;
  }
  void end_item() {
    if (ascii_ && next_tok_ < tok_.size())
      throw IoError(name_, line(), "unexpected extra value " + quote_token(tok_[next_tok_]) +
                                       " (the header declares fewer properties)");
  }
  Where where() const { return ascii_ ? Where{line(), -1} : Where{0, static_cast<std::int64_t>(bytes_.offset())}; }
  std::int64_t line() const { return line_base_ + lines_.number(); }

  double value(Type t, const std::string& what) {
    if (!ascii_) return read_binary(bytes_, t, what);
    if (next_tok_ >= tok_.size())
      throw IoError(name_, line(), "expected " + what + ", the line ends");
    const std::string_view s = tok_[next_tok_++];
    if (is_integer(t)) {
      std::int64_t v = 0;
      if (!parse_int(s, v)) throw IoError(name_, line(), "expected " + what + " (an integer), got " + quote_token(s));
      const auto [lo, hi] = integer_range(t);
      if (v < lo || v > hi)
        throw IoError(name_, line(), "expected " + what + " in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                                         "] (its declared type), got " + quote_token(s));
      return static_cast<double>(v);
    }
    double v = 0;
    if (!parse_double(s, v)) throw IoError(name_, line(), "expected " + what + " (a number), got " + quote_token(s));
    return v;
  }

 private:
  bool ascii_;
  const std::string& name_;
  LineCursor lines_;
  ByteCursor bytes_;
  std::int64_t line_base_ = 0;
  std::vector<std::string_view> tok_;
  std::size_t next_tok_ = 0;
};

int clamp_int(double v) {
  if (!(v > -2147483648.0)) return std::numeric_limits<int>::min();
  if (!(v < 2147483647.0)) return std::numeric_limits<int>::max();
  return static_cast<int>(v);
}

[[noreturn]] void fail_at(const std::string& name, const Where& w, const std::string& msg) {
  throw IoError(name, w.line, msg, w.byte);
}

}  // namespace

MeshSoup parse_ply(std::string_view data, const std::string& name, ReadInfo* info) {
  if (data.empty()) throw IoError(name, 0, "empty file");
  // ---- header ----
  LineCursor cur(data);
  std::string_view line;
  std::vector<std::string_view> tok;
  if (!cur.next(line) || line != "ply") throw IoError(name, 1, "expected 'ply' as the first line");
  std::string format;
  std::vector<Element> elements;
  std::map<std::int64_t, PatchInfo> named_labels;
  bool ended = false;
  while (cur.next(line)) {
    split_tokens(line, tok);
    const std::int64_t ln = cur.number();
    if (tok.empty()) continue;
    if (tok[0] == "end_header") {
      ended = true;
      break;
    }
    if (tok[0] == "comment" || tok[0] == "obj_info") {
      if (tok.size() == 6 && tok[0] == "comment" && tok[1] == "whet_patch") {
        std::int64_t id = 0;
        if (!parse_int(tok[2], id) || id < 0)
          throw IoError(name, ln, "whet_patch comment: expected a label >= 0, got " + quote_token(tok[2]));
        named_labels[id] = PatchInfo{std::string(tok[3]), std::string(tok[4]), std::string(tok[5])};
      }
      continue;
    }
    if (tok[0] == "format") {
      if (tok.size() != 3 || (tok[1] != "ascii" && tok[1] != "binary_little_endian" &&
                              tok[1] != "binary_big_endian"))
        throw IoError(name, ln, "expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
      if (tok[2] != "1.0") throw IoError(name, ln, "unsupported PLY version " + quote_token(tok[2]));
      format = std::string(tok[1]);
      continue;
    }
    if (tok[0] == "element") {
      if (tok.size() != 3) throw IoError(name, ln, "expected 'element NAME COUNT'");
      Element e;
      e.name = std::string(tok[1]);
      e.header_line = ln;
      if (!parse_int(tok[2], e.count) || e.count < 0 || e.count > std::numeric_limits<std::int32_t>::max())
        throw IoError(name, ln, "expected an element count in [0, 2^31), got " + quote_token(tok[2]));
      elements.push_back(std::move(e));
      continue;
    }
    if (tok[0] == "property") {
      if (elements.empty()) throw IoError(name, ln, "'property' before any 'element'");
      Property p;
      if (tok.size() == 5 && tok[1] == "list") {
        p.list = true;
        if (!type_from_name(tok[2], p.count_type) || !is_integer(p.count_type))
          throw IoError(name, ln, "expected an integer list count type, got " + quote_token(tok[2]));
        if (!type_from_name(tok[3], p.type))
          throw IoError(name, ln, "unknown property type " + quote_token(tok[3]));
        p.name = std::string(tok[4]);
      } else if (tok.size() == 3) {
        if (!type_from_name(tok[1], p.type)) throw IoError(name, ln, "unknown property type " + quote_token(tok[1]));
        p.name = std::string(tok[2]);
      } else {
        throw IoError(name, ln, "expected 'property TYPE NAME' or 'property list COUNT_TYPE TYPE NAME'");
      }
      elements.back().props.push_back(std::move(p));
      continue;
    }
    throw IoError(name, ln, "unknown header keyword " + quote_token(tok[0]));
  }
  if (!ended) throw IoError(name, cur.number(), "unexpected end of file: expected 'end_header'");
  if (format.empty()) throw IoError(name, cur.number(), "missing 'format' line in the header");
  const std::int64_t header_lines = cur.number();
  const bool ascii = format == "ascii";
  const bool big = format == "binary_big_endian";
  if (info) {
    info->format = MeshFormat::Ply;
    info->encoding = format;
  }

  // ---- locate the vertex and face properties ----
  const Element* vert = nullptr;
  const Element* face = nullptr;
  for (const auto& e : elements) {
    if (e.name == "vertex" && !vert) vert = &e;
    if (e.name == "face" && !face) face = &e;
  }
  if (!vert) throw IoError(name, header_lines, "the header has no 'vertex' element");
  if (!face) throw IoError(name, header_lines, "the header has no 'face' element");
  int ix[3] = {-1, -1, -1};
  for (std::size_t k = 0; k < vert->props.size(); ++k)
    for (int c = 0; c < 3; ++c)
      if (vert->props[k].name == std::string(1, "xyz"[c]) && !vert->props[k].list) ix[c] = static_cast<int>(k);
  for (int c = 0; c < 3; ++c)
    if (ix[c] < 0)
      throw IoError(name, vert->header_line, std::string("the vertex element has no scalar property '") + "xyz"[c] + "'");
  int iface = -1, ipatch = -1, imat = -1;
  for (std::size_t k = 0; k < face->props.size(); ++k) {
    const auto& p = face->props[k];
    if (p.list && (p.name == "vertex_indices" || p.name == "vertex_index") && iface < 0) iface = static_cast<int>(k);
    if (!p.list && is_integer(p.type) && p.name == "patch") ipatch = static_cast<int>(k);
    if (!p.list && is_integer(p.type) && p.name == "material") imat = static_cast<int>(k);
  }
  if (iface < 0) throw IoError(name, face->header_line, "the face element has no 'vertex_indices' list");
  if (!is_integer(face->props[static_cast<std::size_t>(iface)].type))
    throw IoError(name, face->header_line, "'vertex_indices' must have an integer type");
  const int ilabel = ipatch >= 0 ? ipatch : imat;
  if (face->count == 0) throw IoError(name, face->header_line, "the file declares no faces");
  check_triangle_budget(static_cast<std::uint64_t>(face->count), name, face->header_line);

  // ---- body ----
  const std::size_t body = cur.offset();
  {
    // Cheap sanity check of the declared counts against the bytes available.
    std::uint64_t min_bytes = 0;
    for (const auto& e : elements) {
      std::uint64_t item = 0;
      for (const auto& p : e.props) item += p.list ? type_size(p.count_type) : type_size(p.type);
      if (ascii) item = 1;  // one byte per item at least
      min_bytes += item * static_cast<std::uint64_t>(e.count);
    }
    const std::uint64_t avail = body <= data.size() ? data.size() - body : 0;
    if (min_bytes > avail)
      throw IoError(name, 0,
                    "truncated file: the header declares at least " + std::to_string(min_bytes) +
                        " bytes of data, the file has " + std::to_string(avail) + " after the header",
                    static_cast<std::int64_t>(data.size()));
  }
  BodyReader rd(data, body, ascii, big, name);
  rd.set_first_line(header_lines);
  MeshSoup soup;
  std::vector<std::int64_t> labels;
  PlyExtras extras;
  std::vector<std::size_t> vextra, fextra;  // property indices of extra int properties
  int vrgb[3] = {-1, -1, -1}, frgb[3] = {-1, -1, -1};
  auto collect_extras = [&](const Element& e, std::vector<std::size_t>& idx, int* rgb,
                            std::vector<std::pair<std::string, std::vector<int>>>& out, bool is_face) {
    for (std::size_t k = 0; k < e.props.size(); ++k) {
      const auto& p = e.props[k];
      if (p.list || !is_integer(p.type)) continue;
      if (p.name == "red" && p.type == Type::U8) { rgb[0] = static_cast<int>(k); continue; }
      if (p.name == "green" && p.type == Type::U8) { rgb[1] = static_cast<int>(k); continue; }
      if (p.name == "blue" && p.type == Type::U8) { rgb[2] = static_cast<int>(k); continue; }
      if (is_face && (p.name == "patch" || p.name == "material")) continue;
      idx.push_back(k);
      out.push_back({p.name, {}});
    }
  };
  collect_extras(*vert, vextra, vrgb, extras.vertex_int, false);
  collect_extras(*face, fextra, frgb, extras.face_int, true);
  const bool has_vrgb = vrgb[0] >= 0 && vrgb[1] >= 0 && vrgb[2] >= 0;
  const bool has_frgb = frgb[0] >= 0 && frgb[1] >= 0 && frgb[2] >= 0;

  const std::int64_t nv = vert->count;
  std::vector<double> vals;
  std::vector<std::int32_t> poly;
  for (const auto& e : elements) {
    const bool is_v = &e == vert, is_f = &e == face;
    for (std::int64_t i = 0; i < e.count; ++i) {
      rd.begin_item(e, i);
      vals.assign(e.props.size(), 0.0);
      for (std::size_t k = 0; k < e.props.size(); ++k) {
        const auto& p = e.props[k];
        const std::string what = e.name + " " + std::to_string(i + 1) + " property '" + p.name + "'";
        if (!p.list) {
          const Where w = rd.where();
          vals[k] = rd.value(p.type, what);
          if (is_v && !std::isfinite(vals[k])) fail_at(name, w, "non-finite value of " + what);
          continue;
        }
        const Where wc = rd.where();
        const double cnt = rd.value(p.count_type, "the list count of " + what);
        if (cnt < 0 || cnt > 1e6) fail_at(name, wc, "bad list count " + std::to_string(static_cast<long long>(cnt)) + " of " + what);
        const auto n = static_cast<std::size_t>(cnt);
        if (is_f && static_cast<int>(k) == iface) {
          if (n < 3) fail_at(name, wc, "face " + std::to_string(i + 1) + " has " + std::to_string(n) + " vertices, expected at least 3");
          poly.clear();
          for (std::size_t j = 0; j < n; ++j) {
            const Where w = rd.where();
            const double v = rd.value(p.type, "a vertex index of face " + std::to_string(i + 1));
            if (v < 0 || v >= static_cast<double>(nv))
              fail_at(name, w, "vertex index " + std::to_string(static_cast<long long>(v)) + " of face " +
                                   std::to_string(i + 1) + " out of range [0, " + std::to_string(nv) + ")");
            poly.push_back(static_cast<std::int32_t>(v));
          }
        } else {
          for (std::size_t j = 0; j < n; ++j) rd.value(p.type, "an element of " + what);
        }
      }
      rd.end_item();
      if (is_v) {
        soup.positions.emplace_back(vals[static_cast<std::size_t>(ix[0])], vals[static_cast<std::size_t>(ix[1])],
                                    vals[static_cast<std::size_t>(ix[2])]);
        for (std::size_t q = 0; q < vextra.size(); ++q)
          extras.vertex_int[q].second.push_back(clamp_int(vals[vextra[q]]));
        if (has_vrgb)
          extras.vertex_rgb.push_back({to_channel(vals[static_cast<std::size_t>(vrgb[0])]),
                                       to_channel(vals[static_cast<std::size_t>(vrgb[1])]),
                                       to_channel(vals[static_cast<std::size_t>(vrgb[2])])});
      }
      if (is_f) {
        std::int64_t label = 0;
        if (ilabel >= 0) {
          const double l = vals[static_cast<std::size_t>(ilabel)];
          if (l < 0)
            throw IoError(name, ascii ? rd.line() : 0,
                          "face " + std::to_string(i + 1) + " has a negative " +
                              face->props[static_cast<std::size_t>(ilabel)].name + " label " +
                              std::to_string(static_cast<long long>(l)),
                          ascii ? -1 : static_cast<std::int64_t>(rd.where().byte));
          label = static_cast<std::int64_t>(l);
        }
        for (std::size_t k = 1; k + 1 < poly.size(); ++k) {
          soup.triangles.push_back({poly[0], poly[k], poly[k + 1]});
          labels.push_back(label);
          for (std::size_t q = 0; q < fextra.size(); ++q)
            extras.face_int[q].second.push_back(clamp_int(vals[fextra[q]]));
          if (has_frgb)
            extras.face_rgb.push_back({to_channel(vals[static_cast<std::size_t>(frgb[0])]),
                                       to_channel(vals[static_cast<std::size_t>(frgb[1])]),
                                       to_channel(vals[static_cast<std::size_t>(frgb[2])])});
        }
      }
    }
  }
  // Labels: the distinct values in increasing order become patches 0..k-1.
  if (ilabel >= 0) {
    std::set<std::int64_t> distinct(labels.begin(), labels.end());
    std::map<std::int64_t, std::int32_t> to_patch;
    const bool by_material = ipatch < 0;
    for (auto v : distinct) {
      to_patch[v] = static_cast<std::int32_t>(soup.patches.size());
      auto it = named_labels.find(v);
      if (it != named_labels.end()) {
        soup.patches.push_back(it->second);
      } else {
        PatchInfo pi;
        pi.name = (by_material ? "material" : "patch") + std::to_string(v);
        if (by_material) pi.back_material = "material" + std::to_string(v);
        soup.patches.push_back(pi);
      }
    }
    soup.triangle_patch.reserve(labels.size());
    for (auto v : labels) soup.triangle_patch.push_back(to_patch[v]);
  }
  if (info) info->ply_extras = std::move(extras);
  return soup;
}

namespace {

void check_extra_name(const std::string& n, std::set<std::string>& used) {
  if (n.empty() || n.find_first_of(" \t\r\n") != std::string::npos)
    throw InvalidInput("PLY extra property name '" + n + "' must be a non-empty word");
  if (!used.insert(n).second) throw InvalidInput("PLY property name '" + n + "' is used twice");
}

}  // namespace

std::string format_ply(const MeshSoup& soup, Encoding encoding, const PlyExtras& extras,
                       std::vector<std::string>& warnings) {
  (void)warnings;
  check_soup_for_writing(soup);
  const std::size_t nv = soup.positions.size(), nf = soup.triangles.size();
  std::set<std::string> vnames{"x", "y", "z", "red", "green", "blue"};
  std::set<std::string> fnames{"vertex_indices", "patch", "material", "red", "green", "blue"};
  for (const auto& [n, v] : extras.vertex_int) {
    check_extra_name(n, vnames);
    if (v.size() != nv) throw InvalidInput("PLY vertex property '" + n + "' has " + std::to_string(v.size()) +
                                           " values for " + std::to_string(nv) + " vertices");
  }
  for (const auto& [n, v] : extras.face_int) {
    check_extra_name(n, fnames);
    if (v.size() != nf) throw InvalidInput("PLY face property '" + n + "' has " + std::to_string(v.size()) +
                                           " values for " + std::to_string(nf) + " faces");
  }
  if (!extras.vertex_rgb.empty() && extras.vertex_rgb.size() != nv)
    throw InvalidInput("PLY vertex colours: " + std::to_string(extras.vertex_rgb.size()) + " for " +
                       std::to_string(nv) + " vertices");
  if (!extras.face_rgb.empty() && extras.face_rgb.size() != nf)
    throw InvalidInput("PLY face colours: " + std::to_string(extras.face_rgb.size()) + " for " +
                       std::to_string(nf) + " faces");

  const bool ascii = encoding == Encoding::Ascii;
  const bool big = encoding == Encoding::BinaryBigEndian;
  std::string out = "ply\nformat ";
  out += ascii ? "ascii" : big ? "binary_big_endian" : "binary_little_endian";
  out += " 1.0\ncomment written by whetstone\n";
  if (soup.labelled())
    for (std::size_t p = 0; p < soup.patches.size(); ++p)
      out += "comment whet_patch " + std::to_string(p) + " " +
             token_safe_name(soup.patches[p].name, "patch" + std::to_string(p)) + " " +
             token_safe_name(soup.patches[p].front_material, "outside") + " " +
             token_safe_name(soup.patches[p].back_material, "solid") + "\n";
  out += "element vertex " + std::to_string(nv) + "\nproperty double x\nproperty double y\nproperty double z\n";
  for (const auto& e : extras.vertex_int) out += "property int " + e.first + "\n";
  if (!extras.vertex_rgb.empty()) out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  out += "element face " + std::to_string(nf) + "\nproperty list uchar int vertex_indices\n";
  if (soup.labelled()) out += "property int patch\n";
  for (const auto& e : extras.face_int) out += "property int " + e.first + "\n";
  if (!extras.face_rgb.empty()) out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  out += "end_header\n";

  for (std::size_t i = 0; i < nv; ++i) {
    const Vec3& p = soup.positions[i];
    if (ascii) {
      for (int c = 0; c < 3; ++c) {
        if (c) out += ' ';
        append_double(out, p[c]);
      }
      for (const auto& e : extras.vertex_int) out += " " + std::to_string(e.second[i]);
      if (!extras.vertex_rgb.empty())
        for (auto b : extras.vertex_rgb[i]) out += " " + std::to_string(static_cast<int>(b));
      out += '\n';
    } else {
      for (int c = 0; c < 3; ++c) append_scalar<double>(out, p[c], big);
      for (const auto& e : extras.vertex_int) append_scalar<std::int32_t>(out, e.second[i], big);
      if (!extras.vertex_rgb.empty())
        for (auto b : extras.vertex_rgb[i]) out += static_cast<char>(b);
    }
  }
  for (std::size_t f = 0; f < nf; ++f) {
    const Tri& t = soup.triangles[f];
    if (ascii) {
      out += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]);
      if (soup.labelled()) out += " " + std::to_string(soup.triangle_patch[f]);
      for (const auto& e : extras.face_int) out += " " + std::to_string(e.second[f]);
      if (!extras.face_rgb.empty())
        for (auto b : extras.face_rgb[f]) out += " " + std::to_string(static_cast<int>(b));
      out += '\n';
    } else {
      out += static_cast<char>(3);
      for (int k = 0; k < 3; ++k) append_scalar<std::int32_t>(out, t[k], big);
      if (soup.labelled()) append_scalar<std::int32_t>(out, soup.triangle_patch[f], big);
      for (const auto& e : extras.face_int) append_scalar<std::int32_t>(out, e.second[f], big);
      if (!extras.face_rgb.empty())
        for (auto b : extras.face_rgb[f]) out += static_cast<char>(b);
    }
  }
  return out;
}

}  // namespace whet

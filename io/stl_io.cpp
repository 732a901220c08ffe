// STL reader and writer. Binary STL: 32-bit float corners, no shared vertices, no
// labels. ASCII STL: each `solid NAME ... endsolid` block becomes one labelled patch.
#include <cmath>
#include "io/resource_limits.h"
#include <limits>

#include "io/binary_scan.h"
#include "io/mesh_io.h"
#include "io/text_scan.h"
#include "kernel/errors.h"

namespace whet {

using namespace io_detail;

namespace {

bool starts_with_solid(std::string_view data) {
  std::size_t i = 0;
  while (i < data.size() && (data[i] == ' ' || data[i] == '\t' || data[i] == '\r' || data[i] == '\n')) ++i;
  return data.substr(i, 5) == "solid" &&
         (i + 5 == data.size() || static_cast<unsigned char>(data[i + 5]) <= 32);
}

MeshSoup parse_binary_stl(std::string_view data, const std::string& name) {
  if (data.size() < 84)
    throw IoError(name, 0, "truncated binary STL: expected an 84-byte header, file has " +
                               std::to_string(data.size()) + " bytes",
                  static_cast<std::int64_t>(data.size()));
  ByteCursor cur(data, 80, false, name);
  const std::uint32_t n = cur.read<std::uint32_t>("triangle count");
  const std::uint64_t expected = 84ull + 50ull * n;
  if (expected != data.size()) {
    if (data.size() < expected)
      throw IoError(name, 0, "truncated binary STL: header declares " + std::to_string(n) +
                                 " triangles (" + std::to_string(expected) + " bytes), file has " +
                                 std::to_string(data.size()) + " bytes",
                    static_cast<std::int64_t>(84ull + 50ull * ((data.size() - 84) / 50)));
    throw IoError(name, 0, "binary STL has " + std::to_string(data.size() - expected) +
                               " bytes after the " + std::to_string(n) + " declared triangles",
                  static_cast<std::int64_t>(expected));
  }
  if (n == 0) throw IoError(name, 0, "binary STL declares no triangles", 80);
  check_triangle_budget(n, name);
  if (n > static_cast<std::uint32_t>(std::numeric_limits<std::int32_t>::max() / 3))
    throw IoError(name, 0, "too many triangles", 80);
  MeshSoup soup;
  soup.positions.reserve(3ull * n);
  soup.triangles.reserve(n);
  for (std::uint32_t t = 0; t < n; ++t) {
    cur.skip(12, "facet normal");
    for (int k = 0; k < 3; ++k) {
      const std::size_t at = cur.offset();
      Vec3 p;
      for (int c = 0; c < 3; ++c) p[c] = static_cast<double>(cur.read<float>("vertex coordinate"));
      if (!p.allFinite())
        throw IoError(name, 0, "non-finite vertex coordinate in triangle " + std::to_string(t + 1),
                      static_cast<std::int64_t>(at));
      soup.positions.push_back(p);
    }
    cur.skip(2, "attribute byte count");
    const auto b = static_cast<std::int32_t>(3 * t);
    soup.triangles.push_back({b, b + 1, b + 2});
  }
  return soup;
}

struct Tok {
  std::string_view text;
  std::int64_t line;
};

MeshSoup parse_ascii_stl(std::string_view data, const std::string& name) {
  // Tokenise the whole file, keeping each token's line and each line's text (for names).
  std::vector<Tok> toks;
  std::vector<std::string_view> lines;
  {
    LineCursor cur(data);
    std::string_view line;
    std::vector<std::string_view> t;
    while (cur.next(line)) {
      lines.push_back(line);
      split_tokens(line, t);
      for (auto s : t) toks.push_back({s, cur.number()});
    }
  }
  std::size_t i = 0;
  const std::int64_t last_line = static_cast<std::int64_t>(lines.size());
  auto expect = [&](std::string_view word, const char* context) {
    if (i >= toks.size())
      throw IoError(name, last_line, std::string("unexpected end of file: expected '") +
                                         std::string(word) + "' " + context);
    if (toks[i].text != word)
      throw IoError(name, toks[i].line, std::string("expected '") + std::string(word) + "' " +
                                            context + ", got " + quote_token(toks[i].text));
    ++i;
  };
  auto number = [&](const char* what) {
    if (i >= toks.size())
      throw IoError(name, last_line, std::string("unexpected end of file: expected a ") + what);
    double v = 0;
    if (!parse_double(toks[i].text, v))
      throw IoError(name, toks[i].line, std::string("expected a ") + what + ", got " + quote_token(toks[i].text));
    if (!std::isfinite(v))
      throw IoError(name, toks[i].line, std::string("non-finite ") + what + " " + quote_token(toks[i].text));
    ++i;
    return v;
  };

  MeshSoup soup;
  while (i < toks.size()) {
    const std::int64_t solid_line = toks[i].line;
    expect("solid", "to start a solid");
    // The name is the rest of the `solid` line.
    std::string sname;
    {
      std::string_view line = lines[static_cast<std::size_t>(solid_line - 1)];
      const auto at = line.find("solid");
      std::vector<std::string_view> t;
      split_tokens(line.substr(at + 5), t);
      for (std::size_t k = 0; k < t.size(); ++k) sname += (k ? " " : "") + std::string(t[k]);
      while (i < toks.size() && toks[i].line == solid_line) ++i;
    }
    const auto label = static_cast<std::int32_t>(soup.patches.size());
    PatchInfo info;
    info.name = sname.empty() ? "solid" + std::to_string(label) : sname;
    soup.patches.push_back(info);
    while (true) {
      if (i >= toks.size())
        throw IoError(name, last_line, "unexpected end of file: expected 'facet' or 'endsolid'");
      if (toks[i].text == "endsolid") {
        const std::int64_t l = toks[i].line;
        ++i;
        while (i < toks.size() && toks[i].line == l) ++i;  // optional name
        break;
      }
      expect("facet", "or 'endsolid'");
      expect("normal", "after 'facet'");
      for (int k = 0; k < 3; ++k) number("normal component");
      expect("outer", "after the facet normal");
      expect("loop", "after 'outer'");
      std::vector<std::int32_t> poly;
      while (i < toks.size() && toks[i].text == "vertex") {
        ++i;
        Vec3 p;
        for (int k = 0; k < 3; ++k) p[k] = number("vertex coordinate");
        poly.push_back(static_cast<std::int32_t>(soup.positions.size()));
        soup.positions.push_back(p);
      }
      if (poly.size() < 3) {
        const std::int64_t l = i < toks.size() ? toks[i].line : last_line;
        throw IoError(name, l, "facet with " + std::to_string(poly.size()) +
                                   " vertices, expected at least 3");
      }
      expect("endloop", "after the facet's vertices");
      expect("endfacet", "after 'endloop'");
      for (std::size_t k = 1; k + 1 < poly.size(); ++k) {
        soup.triangles.push_back({poly[0], poly[k], poly[k + 1]});
        soup.triangle_patch.push_back(label);
      }
    }
  }
  if (soup.triangles.empty()) throw IoError(name, last_line, "ASCII STL contains no facets");
  return soup;
}

// Unit CCW normal (zero for a degenerate triangle).
Vec3 facet_normal(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = (b - a).cross(c - a);
  const double len = n.norm();
  return len > 0 ? Vec3(n / len) : Vec3::Zero();
}

void append_vec_text(std::string& out, const Vec3& p) {
  for (int c = 0; c < 3; ++c) {
    out += ' ';
    append_double(out, p[c]);
  }
}

}  // namespace

MeshSoup parse_stl(std::string_view data, const std::string& name, ReadInfo* info) {
  if (data.empty()) throw IoError(name, 0, "empty file");
  bool binary = !starts_with_solid(data);
  if (!binary && data.size() >= 84) {
    std::uint32_t n;
    std::memcpy(&n, data.data() + 80, 4);
    if constexpr (std::endian::native == std::endian::big) n = __builtin_bswap32(n);
    if (84ull + 50ull * n == data.size()) binary = true;  // binary file whose header says "solid"
  }
  if (info) {
    info->format = MeshFormat::Stl;
    info->encoding = binary ? "binary_little_endian" : "ascii";
  }
  return binary ? parse_binary_stl(data, name) : parse_ascii_stl(data, name);
}

std::string format_stl(const MeshSoup& soup, Encoding encoding, std::vector<std::string>& warnings) {
  check_soup_for_writing(soup);
  bool default_materials = true;
  for (const auto& p : soup.patches)
    default_materials = default_materials && p.front_material == "outside" && p.back_material == "solid";
  if (soup.labelled() && !default_materials)
    warnings.push_back("STL cannot carry materials: patch materials dropped");
  std::string out;
  if (encoding == Encoding::Ascii) {
    auto write_tri = [&](const Tri& t) {
      const Vec3 n = facet_normal(soup.positions[t[0]], soup.positions[t[1]], soup.positions[t[2]]);
      out += "  facet normal";
      for (int c = 0; c < 3; ++c) {
        out += ' ';
        append_float(out, static_cast<float>(n[c]));
      }
      out += "\n    outer loop\n";
      for (int k = 0; k < 3; ++k) {
        out += "      vertex";
        append_vec_text(out, soup.positions[t[k]]);
        out += '\n';
      }
      out += "    endloop\n  endfacet\n";
    };
    if (!soup.labelled()) {
      out += "solid whetstone\n";
      for (const auto& t : soup.triangles) write_tri(t);
      out += "endsolid whetstone\n";
    } else {
      for (std::size_t p = 0; p < soup.patches.size(); ++p) {
        const std::string nm = token_safe_name(soup.patches[p].name, "patch" + std::to_string(p));
        out += "solid " + nm + "\n";
        for (std::size_t t = 0; t < soup.triangles.size(); ++t)
          if (soup.triangle_patch[t] == static_cast<std::int32_t>(p)) write_tri(soup.triangles[t]);
        out += "endsolid " + nm + "\n";
      }
    }
    return out;
  }
  if (encoding == Encoding::BinaryBigEndian)
    warnings.push_back("binary STL is always little endian: wrote little endian");
  if (soup.labelled() && soup.patches.size() > 1)
    warnings.push_back("binary STL cannot carry patches: " + std::to_string(soup.patches.size()) +
                       " patches written as one mesh (ASCII STL keeps them as solids)");
  bool lossy = false;
  std::string header = "whetstone binary STL";
  header.resize(80, ' ');
  out += header;
  append_scalar<std::uint32_t>(out, static_cast<std::uint32_t>(soup.triangles.size()), false);
  for (const auto& t : soup.triangles) {
    const Vec3 n = facet_normal(soup.positions[t[0]], soup.positions[t[1]], soup.positions[t[2]]);
    for (int c = 0; c < 3; ++c) append_scalar<float>(out, static_cast<float>(n[c]), false);
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) {
        const double x = soup.positions[t[k]][c];
        const float f = static_cast<float>(x);
        lossy = lossy || static_cast<double>(f) != x;
        append_scalar<float>(out, f, false);
      }
    append_scalar<std::uint16_t>(out, 0, false);
  }
  if (lossy) warnings.push_back("binary STL stores 32-bit floats: some coordinates were rounded");
  return out;
}

}  // namespace whet

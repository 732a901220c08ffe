// OFF reader and writer (text). OFF carries positions and polygons only: no labels.
#include <cmath>
#include "io/resource_limits.h"
#include <limits>

#include "io/mesh_io.h"
#include "io/text_scan.h"
#include "kernel/errors.h"

namespace whet {

using namespace io_detail;

namespace {

// Next line with content (comments after '#' removed), tokenised; false at the end.
bool next_content_line(LineCursor& cur, std::vector<std::string_view>& tok) {
  std::string_view line;
  while (cur.next(line)) {
    const auto hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    split_tokens(line, tok);
    if (!tok.empty()) return true;
  }
  return false;
}

std::int64_t parse_count(std::string_view t, const std::string& name, std::int64_t line,
                         const char* what) {
  std::int64_t v = 0;
  if (!parse_int(t, v)) throw IoError(name, line, std::string("expected the ") + what +
                                                      " count (an integer), got " + quote_token(t));
  if (v < 0) throw IoError(name, line, std::string("negative ") + what + " count " + std::to_string(v));
  if (v > std::numeric_limits<std::int32_t>::max())
    throw IoError(name, line, std::string(what) + " count " + std::to_string(v) + " is too large");
  return v;
}

}  // namespace

MeshSoup parse_off(std::string_view text, const std::string& name) {
  require_not_blank(text, name);
  LineCursor cur(text);
  std::vector<std::string_view> tok;
  if (!next_content_line(cur, tok)) throw IoError(name, 0, "empty file (only comments)");
  const std::string_view head = tok[0];
  if (head.size() < 3 || head.substr(head.size() - 3) != "OFF")
    throw IoError(name, cur.number(), "expected the 'OFF' header, got " + quote_token(head));
  if (head.find_first_of("0123456789n") != std::string_view::npos)
    throw IoError(name, cur.number(), "unsupported OFF variant " + quote_token(head) +
                                          " (only 3-D OFF, COFF, NOFF, STOFF)");
  std::size_t first = 1;
  if (tok.size() > 1 && tok[1] == "BINARY")
    throw IoError(name, cur.number(), "binary OFF is not supported");
  if (tok.size() == 1) {
    if (!next_content_line(cur, tok))
      throw IoError(name, cur.number() + 1, "unexpected end of file: expected vertex and face counts");
    first = 0;
  }
  if (tok.size() < first + 2)
    throw IoError(name, cur.number(), "expected vertex and face counts 'NV NF [NE]'");
  const std::int64_t nv = parse_count(tok[first], name, cur.number(), "vertex");
  const std::int64_t nf = parse_count(tok[first + 1], name, cur.number(), "face");
  if (tok.size() > first + 2) parse_count(tok[first + 2], name, cur.number(), "edge");
  // Every vertex and face takes at least one line of 2+ bytes.
  if (static_cast<std::uint64_t>(nv + nf) > text.size())
    throw IoError(name, cur.number(), "vertex and face counts (" + std::to_string(nv) + ", " +
                                          std::to_string(nf) + ") exceed what the file can hold");
  if (nf == 0) throw IoError(name, cur.number(), "the file declares no faces");
  check_triangle_budget(static_cast<std::uint64_t>(nf), name, cur.number());

  MeshSoup soup;
  soup.positions.reserve(static_cast<std::size_t>(nv));
  for (std::int64_t i = 0; i < nv; ++i) {
    if (!next_content_line(cur, tok))
      throw IoError(name, cur.number() + 1, "unexpected end of file: expected vertex " +
                                                std::to_string(i + 1) + " of " + std::to_string(nv));
    if (tok.size() < 3)
      throw IoError(name, cur.number(), "expected 3 coordinates, got " + std::to_string(tok.size()));
    Vec3 p;
    for (int k = 0; k < 3; ++k) {
      if (!parse_double(tok[k], p[k]))
        throw IoError(name, cur.number(), "expected a number, got " + quote_token(tok[k]));
      if (!std::isfinite(p[k]))
        throw IoError(name, cur.number(), "non-finite coordinate " + quote_token(tok[k]));
    }
    for (std::size_t k = 3; k < tok.size(); ++k) {
      double extra;
      if (!parse_double(tok[k], extra))
        throw IoError(name, cur.number(), "expected a number, got " + quote_token(tok[k]));
    }
    soup.positions.push_back(p);
  }
  std::vector<std::int32_t> poly;
  for (std::int64_t f = 0; f < nf; ++f) {
    if (!next_content_line(cur, tok))
      throw IoError(name, cur.number() + 1, "unexpected end of file: expected face " +
                                                std::to_string(f + 1) + " of " + std::to_string(nf));
    std::int64_t n = 0;
    if (!parse_int(tok[0], n))
      throw IoError(name, cur.number(), "expected the face's vertex count, got " + quote_token(tok[0]));
    if (n < 3)
      throw IoError(name, cur.number(), "face with " + std::to_string(n) + " vertices, expected at least 3");
    if (static_cast<std::size_t>(n) + 1 > tok.size())
      throw IoError(name, cur.number(), "face declares " + std::to_string(n) + " vertices but lists " +
                                            std::to_string(tok.size() - 1));
    poly.clear();
    for (std::int64_t k = 1; k <= n; ++k) {
      std::int64_t idx = 0;
      const auto t = tok[static_cast<std::size_t>(k)];
      if (!parse_int(t, idx))
        throw IoError(name, cur.number(), "expected a vertex index, got " + quote_token(t));
      if (idx < 0 || idx >= nv)
        throw IoError(name, cur.number(), "vertex index " + std::to_string(idx) +
                                              " out of range [0, " + std::to_string(nv) + ")");
      poly.push_back(static_cast<std::int32_t>(idx));
    }
    for (std::size_t k = static_cast<std::size_t>(n) + 1; k < tok.size(); ++k) {
      double extra;
      if (!parse_double(tok[k], extra))
        throw IoError(name, cur.number(), "expected a colour value, got " + quote_token(tok[k]));
    }
    for (std::size_t k = 1; k + 1 < poly.size(); ++k) soup.triangles.push_back({poly[0], poly[k], poly[k + 1]});
  }
  return soup;
}

std::string format_off(const MeshSoup& soup, std::vector<std::string>& warnings) {
  check_soup_for_writing(soup);
  if (soup.labelled() && soup.patches.size() > 1)
    warnings.push_back("OFF cannot carry patches or materials: " + std::to_string(soup.patches.size()) +
                       " patches written as one mesh");
  else if (soup.labelled() && !soup.patches.empty() &&
           (soup.patches[0].front_material != "outside" || soup.patches[0].back_material != "solid"))
    warnings.push_back("OFF cannot carry materials: patch materials dropped");
  std::string out = "OFF\n";
  out += std::to_string(soup.positions.size()) + " " + std::to_string(soup.triangles.size()) + " 0\n";
  for (const auto& p : soup.positions) {
    append_double(out, p.x());
    out += ' ';
    append_double(out, p.y());
    out += ' ';
    append_double(out, p.z());
    out += '\n';
  }
  for (const auto& t : soup.triangles)
    out += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
  return out;
}

}  // namespace whet

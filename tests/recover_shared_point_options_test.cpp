// RecoverOptions::final_slivers_shared_point and final_collapse_shared_point (sp16) are
// range-checked with the other options, before any step runs: before session 17 an out-of-
// range value reached EdgeCollapse, which took 3 as 2 without a word, and the sliver
// clean-up, which refused it late in the run.
#include <doctest/doctest.h>

#include <string>

#include "kernel/errors.h"
#include "recover/recover_sharp_edges.h"

using namespace whet;

namespace {

// A closed tetrahedron: small, valid, and enough for recover_sharp_edges to start.
PatchComplex tetrahedron() {
  MeshSoup soup;
  soup.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  soup.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  return PatchComplex::from_soup(soup);
}

void check_refused(const RecoverOptions& o, const char* name) {
  PatchComplex c = tetrahedron();
  const Vec3 before = c.position(3);
  try {
    recover_sharp_edges(c, o);
    FAIL("accepted an out-of-range " << std::string(name));
  } catch (const InvalidInput& e) {
    CHECK(std::string(e.what()).find(name) != std::string::npos);
  }
  CHECK(c.position(3) == before);  // refused before anything moved
}

}  // namespace

TEST_CASE("recover_sharp_edges: the final collapses' shared-point modes outside 0..2 are refused up front") {
  for (const int bad : {-1, 3}) {
    RecoverOptions slivers;
    slivers.final_slivers_shared_point = bad;
    check_refused(slivers, "final_slivers_shared_point");
    RecoverOptions collapse;
    collapse.final_collapse_shared_point = bad;
    check_refused(collapse, "final_collapse_shared_point");
  }
  for (const int ok : {0, 1, 2}) {
    RecoverOptions o;
    o.final_slivers_shared_point = ok;
    o.final_collapse_shared_point = ok;
    PatchComplex c = tetrahedron();
    CHECK_NOTHROW(recover_sharp_edges(c, o));
  }
}

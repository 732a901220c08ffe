#pragma once
// kd20 (session 20): at corners of three faces, the near units of a face re-encoded from the
// same face's far ring where the two fits disagree (class C). Near a rounded corner the
// units of a face after geometry recovering tilt towards the neighbouring side (kc19: the
// top's units within 3 ||e|| of the corner a median 12 degrees, their fit 8.3 degrees off,
// while 3-6 ||e|| out the same face fits within 3.6 degrees), so Eq. 4 in VertexSharpen
// puts the rim points 0.5-0.6 ||e|| above the true face and the side triangles there flip.
// Bounding the loop's moves traded flips between rows (kc19); this corrects the units and
// only where a face's near and far fits differ by more than tilt_deg. Ours (issue 7), not
// in the paper. docs/recover-notes.md "..., class C: the corner units refitted from the far
// ring (session 20, kd20)".
#include <span>

#include "kernel/patch_complex.h"
#include "recover/hermite.h"

namespace whet {

/// Options of the corner unit refit. Lengths as multiples of sigma_c.
struct CornerUnitRefitOptions {
  double sigma_c = 0.0;       ///< model units; 0 = off (the field comes back as it is)
  double tilt_deg = 6.0;      ///< refit a face whose near and far fits differ by more than
                              ///< this (degrees; 0 = off). Measured at corners: a gap of 6 or
                              ///< more has the far fit nearer the truth in every case, under 5
                              ///< in 40-95 % (docs/recover-notes.md, kd20). The pipeline's
                              ///< RecoverOptions::corner_refit_deg, same default (session 22)
  double cluster_deg = 20.0;  ///< units within this of a face's mean normal form the face
  double min_share = 0.1;     ///< a face holds at least this share of the support's weight
  double corner_det = 0.35;   ///< three faces with |n1 . (n2 x n3)| >= this make a corner
                              ///< (a blend's units lie between two faces' normals: ~0)
  double far_rel = 4.0;       ///< the far ring: 2 sigma_c .. far_rel sigma_c from the point
  double far_deg = 12.0;      ///< far units within this of the near fit's normal ...
  double far_band_rel = 1.0;  ///< ... and this far (x sigma_c) of its plane
  int far_min_units = 5;      ///< fewer far units: no far fit, the face is left alone
  /// A refitted face whose far ring is flat also has its near units' centres moved along the
  /// flat part's normal onto its plane, each by at most offset_rel (x sigma_c; 0 = normals
  /// only). Rounded sampling leaves a face's last units before a corner sunk 0.2-0.45 ||e||
  /// inside its plane, and Eq. 4 put the face's points there (kf22's place flips, session
  /// 23). The ring's flat part: its units within offset_flat_deg of the part's own mean
  /// normal (three passes from the far fit); the ring counts as flat when that part holds at
  /// least offset_flat_share of the ring's area (1 = the whole ring, session 23's rule;
  /// 0.75 since session 24: another face's blend at the ring's edge, 3-6 ||e|| out, made
  /// random seed 1 rand_poly_0's rings fail the whole-ring rule, and a place flip stayed).
  /// Not on a face whose flat part holds fewer than offset_min_far_units units: a narrow
  /// face (unseen thin_rib's end, 6 units: its hausdorff at sn64 went over the input's).
  double offset_rel = 0.3;
  double offset_flat_deg = 4.5;
  double offset_flat_share = 0.75;
  /// A flat part short of the whole ring counts only when its centroid lies at least this
  /// far from the corner point (x sigma_c; the ring spans 2 .. far_rel): a band at the
  /// ring's inner edge does not fix its plane's tilt along the radius (sweep rd48
  /// concave_corner, session 24: bands at 2.1-2.3 sigma_c, 6 degrees off the truth; any
  /// bound in 2.35-2.6 gave the same flips on the probe rows).
  double offset_flat_min_dist_rel = 2.5;
  int offset_min_far_units = 20;
  /// No corner within far_rel sigma_c of a corner of an isolated face (kernel/faces_around.h
  /// is_isolated_face: an inverted triangle the builder cut off, held by
  /// recover/isolated_face_hold.h) is refitted: the hostile duplicated + inverted box took
  /// a flip beside one (session 21, ke21).
  bool clear_of_isolated = true;
};

/// What the refit did.
struct CornerUnitRefitReport {
  int corners = 0;  ///< sharp points at a corner of three faces
  int faces = 0;    ///< (corner, face) pairs whose near units were refitted
  int units = 0;    ///< units re-encoded (each counted once)
  int offset_faces = 0;  ///< of `faces`, those whose far ring was flat (offsets applied)
  int offset_partial = 0;  ///< of `offset_faces`, those whose flat part was not the whole ring
  int offset_units = 0;  ///< units whose centre moved (each counted once)
};

/// The Hermite field with, at each corner of three faces, the near units (centre within
/// 2 sigma_c of the corner point) of each face whose near fit (the face's weighted mean
/// normal, weights a_f W_c of Eq. 4) and far fit (the area-weighted mean normal of the same
/// patches' units 2 sigma_c .. far_rel sigma_c away, within far_deg of the near fit and
/// far_band_rel sigma_c of its plane) differ by more than tilt_deg given the far fit's
/// normal (the mean of the far fits when several corners claim a unit); centres, areas and
/// every other unit as they were. Corners (GT-free): the sharp points (`sharp_point` per
/// PointId; boundary and unused points excepted) whose 2 sigma_c support, clustered greedily
/// by normal (cluster_deg), holds three faces of at least min_share of the weight each with
/// |n1 . (n2 x n3)| >= corner_det. Decisions read the input field only (order-free).
/// Pre-condition: `field` recorded on `complex`'s patches.
HermiteCollection corner_unit_refit(const PatchComplex& complex, std::span<const char> sharp_point,
                                    const HermiteCollection& field,
                                    const CornerUnitRefitOptions& options,
                                    CornerUnitRefitReport* report = nullptr);

}  // namespace whet

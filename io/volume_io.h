#pragma once
// Volume files for CAE users: scalar fields on regular grids. Formats (docs/sampling.md):
//  - VTK legacy STRUCTURED_POINTS (.vtk), ASCII or BINARY (big-endian), POINT_DATA or
//    CELL_DATA SCALARS of type bit-free integer/float kinds; CELL_DATA is read as nodes at
//    the cell centres. SPACING (or ASPECT_RATIO) must be equal on the three axes.
//  - NumPy .npy (format 1.0/2.0/3.0), dtypes float32, float64, uint8 (also int8, int16,
//    uint16, int32, uint32), either endianness, 3-D. Axis order: array axis 0 is x, axis 1
//    is y, axis 2 is z, i.e. a[i, j, k] is node (i, j, k); C order (z fastest in the file)
//    and Fortran order are both read. Origin 0 and spacing 1 unless a sidecar
//    `NAME.npy.json` gives "origin" and "spacing".
//  - raw binary + JSON sidecar: `NAME.json` = {"dims": [nx, ny, nz], "spacing": s,
//    "origin": [x, y, z], "type": "float32|float64|uint8|int8|int16|uint16|int32|uint32",
//    "endian": "little|big" (default little), "file": "NAME.raw" (default: same stem,
//    .raw)}; values x fastest. Reading either the .json or the .raw works.
#include <filesystem>
#include <string>

#include "kernel/grid.h"

namespace whet {

enum class VolumeFormat { Vtk, Npy, Raw };

/// The volume format for a path's extension (.vtk, .npy, .raw or .json), or throws
/// IoError naming the file.
VolumeFormat volume_format_from_extension(const std::filesystem::path& path);

/// Reads a volume file (format by extension). Throws IoError with the file and the line
/// (text) or byte offset (binary) of the problem: unknown extension, bad or missing header
/// field, unsupported type or layout, anisotropic spacing, fewer or more values than the
/// dimensions say, non-finite values (NaN, Inf), dims < 2 on an axis.
ScalarGrid read_volume(const std::filesystem::path& path);

struct VolumeWriteOptions {
  /// VTK only: BINARY (big-endian float64) when true, ASCII otherwise.
  bool vtk_binary = true;
};

/// Writes a volume (format by extension: .vtk, .npy as float64 C order with a sidecar
/// NAME.npy.json when origin/spacing are not 0/1, .raw or .json as float64 little-endian
/// raw + sidecar). Atomic: each file goes to a temporary file in the same folder and is
/// renamed. Throws InvalidInput for a grid that fails check_scalar_grid, IoError when a
/// file cannot be written.
void write_volume(const std::filesystem::path& path, const ScalarGrid& grid,
                  const VolumeWriteOptions& options = {});

}  // namespace whet

// Where a mesh vertex lies with respect to the input complex (paper 2.4, topology).
#pragma once

namespace isotet::detail {

/// The numeric values match TetMesh::pointDimension; Far marks the bounding-box corners
/// inserted at initialization (paper 2.3), which are never output.
enum class VertexKind : signed char
{
  Far = -1,
  Feature = 0,
  Crease = 1,
  Surface = 2,
  Interior = 3,
};

} // namespace isotet::detail

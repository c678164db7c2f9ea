#pragma once
/// Basic index and real types shared by every layer.
#include <cstdint>

namespace aniso {

/// Index of a vertex, cell or facet. 0-based; negative values mean "none". 32 bits by default
/// (half the memory of the connectivity); 64 with -DANISO_INDEX64=ON for meshes of more than
/// 2^31 - 1 entities.
#ifdef ANISO_INDEX64
using Index = std::int64_t;
#else
using Index = std::int32_t;
#endif
inline constexpr Index kNone = -1;

}  // namespace aniso

#pragma once
// Basic numeric types shared by every part of tlsph. All quantities are SI.
#include <Eigen/Dense>
#include <cstdint>

namespace tlsph {

using Real = double;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
// Particle indices are 32-bit: 2^31 particles is far beyond a shared-memory run, and halving the
// index size halves the neighbour list's memory traffic.
using Index = std::int32_t;
// CSR offsets can exceed 2^31 (10^6 particles x 60 neighbours is close), so they are 64-bit.
using Offset = std::int64_t;

}  // namespace tlsph

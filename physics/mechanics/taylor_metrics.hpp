#pragma once
// Final shape of a Taylor impact specimen (paper §8.1, method.md §5): final length H,
// impact-face diameter D, and diameter W at 20 % of the initial length from the impact face,
// measured from particle positions. A particle occupies its centre plus half a spacing in every
// direction (the reference spacing, as the paper's measure), or, with Extent::Deformed, the
// image of that half-cube under its deformation gradient (half-extent along a unit direction e:
// dr/2 |F^T e|), which follows the stretched particles of the mushroomed face.
#include "framework/body.hpp"

namespace tlsph {

struct TaylorMetrics {
  Real length = 0.0;        // H (m)
  Real faceDiameter = 0.0;  // D (m)
  Real diameterAt = 0.0;    // W (m), at `fraction` of the initial length from the face

  // Error of eq. 73: (|dW|/W + |dD|/D + |dH|/H) / 3 against a reference (e.g. the experiment).
  Real error(const TaylorMetrics& reference) const;
  // Holmquist & Johnson (1991) Armco iron at 221 m/s: H 19.8 mm, D 13.7 mm, W 8.8 mm.
  static TaylorMetrics armcoIronExperiment() { return TaylorMetrics{19.8e-3, 13.7e-3, 8.8e-3}; }
};

enum class TaylorExtent { HalfSpacing, Deformed };

// axis: unit vector along the rod from the impact face towards the rear. initialLength: L0 (m).
// The axis line passes through the centroid of the particles. Deformed extents read the body's
// "deformation_gradient" field (identity if absent).
TaylorMetrics measureTaylorSpecimen(const Body& body, const Vec3& axis, Real initialLength,
                                    Real fraction = 0.2,
                                    TaylorExtent extent = TaylorExtent::HalfSpacing);

}  // namespace tlsph

#pragma once
// One ParaView frame of one body: an unstructured grid of vertex cells at the current particle
// positions, with every output field as point data.
#include <string>

#include "framework/fields.hpp"

namespace tlsph {

// Writes `fields` (a body's field store) to the .vtu file `path`, atomically:
//   points      = the Vector field "position" (current configuration, m)
//   point data  = every field with FieldInfo::output, named after the field: Scalar -> 1
//                 component, Vector -> 3, Tensor -> 9 (row-major), Integer -> vtkIntArray
//   field data  = "TIME" (s, one double, which ParaView shows as the time) and "units" (strings
//                 "name: unit", one per point-data array)
void writeVtu(const std::string& path, const FieldStore& fields, Real time);

}  // namespace tlsph

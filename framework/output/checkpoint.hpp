#pragma once
// checkpoint.h5: the full state of a run (HDF5, serial), from which a run can be restarted.
//   /                        attributes time (s, double), step (int64), format_version (int32)
//   /bodies/<body>/<field>   one dataset per field, every field (not only output ones):
//                            Scalar (n), Vector (n x 3), Tensor (n x 3 x 3, row-major) as
//                            float64, Integer (n) as int32; attributes unit, owner
//   /tools/<tool>/           displacement (3, m), force (3, N), work (scalar, J)
//   /modules/<module>/<name> extra 1-D float64 arrays a module saves (integrator history, ...)
// HDF5 itself is only included by checkpoint.cpp.
#include <map>
#include <string>
#include <vector>

#include "framework/output/module_state.hpp"
#include "framework/scene.hpp"

namespace tlsph {

// 2 (session 25): the mechanics module's energy account has a twelfth term (friction).
inline constexpr int kCheckpointFormatVersion = 2;

// Writes the scene (and `modules`) to `path`, atomically. std::runtime_error naming the file and
// the failed operation if the file cannot be written.
void writeCheckpoint(const std::string& path, const Scene& scene, const ModuleState& modules = {});

// Restores the scene's time and step and every field of every body and tool of `scene` from
// `path`, matching bodies, tools and fields by name; returns the module state found in the file.
// Everything is checked before anything is changed, so on error the scene is untouched. An
// InputError names the file and what is missing or mismatched (a body, tool or field absent from
// the file, a particle count, a field type, a format version). Fields in the file that the
// scene does not have are ignored (a module that was switched off).
ModuleState readCheckpoint(const std::string& path, Scene& scene);

}  // namespace tlsph

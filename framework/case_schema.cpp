#include "framework/case_schema.hpp"

#include "framework/body.hpp"
#include "framework/module.hpp"
#include "framework/output/output_manager.hpp"

namespace tlsph {

Schema caseSchema() {
  Schema s("case",
           "A tlsph case file (YAML). Sections, top-down: materials, bodies, tools, modules, "
           "coupling, time, output, metrics. All quantities in SI units; a number may also be "
           "written {value: 25.4, unit: mm} with a unit of the same quantity.");
  s.string("title", "one-line description of the case").defaultValue("\"\"");
  s.string("units", "unit system of every number in the file; only SI is supported")
      .defaultValue("SI").oneOf({"SI"});
  s.sectionList("materials", "materials, referred to by name from the bodies")
      .documentedBy("material");
  s.sectionList("bodies", "deformable bodies of particles").documentedBy("body");
  s.sectionList("tools", "rigid tools (planes, boxes, cylinders)").defaultValue("[]")
      .documentedBy("plane");
  s.section("modules", "physics modules to run, each with its own section")
      .documentedBy("modules");
  s.section("coupling", "coupling manager: exchanges between modules and the coupling window")
      .defaultValue("{}").documentedBy("coupling");
  s.section("time", "time control").documentedBy("time");
  s.section("output", "outputs: frames, history, checkpoint").defaultValue("{}")
      .documentedBy("output");
  s.sectionList("metrics", "measurements written into summary.json metrics at the end")
      .defaultValue("[]").documentedBy("metric");
  return s;
}

Schema bodySchema() {
  Schema s("body", "A deformable body filled with particles.");
  s.string("name", "name of the body (outputs, references from other sections)").name();
  s.string("material", "name of a material of the materials section");
  s.section("geometry", "shape filled with particles (type: box, cylinder, sphere, file)")
      .documentedBy("cylinder");
  s.real("spacing", "m", "particle spacing of the cubic lattice").positive();
  s.real("smoothing_ratio", "1", "smoothing length h over the spacing (support radius is 2h)")
      .defaultValue(1.5).atLeast(0.5, false).atMost(4.0);
  s.string("kernel", "SPH kernel").defaultValue("wendland-c2").oneOf({"wendland-c2", "cubic-spline"});
  s.vec3("initial_velocity", "m/s", "initial velocity of every particle").defaultValue("[0, 0, 0]");
  s.real("initial_temperature", "K", "initial temperature of every particle")
      .defaultValue(293.15).positive();
  s.real("max_particles", "1",
         "largest particle count this body may have; a guard against a mistyped spacing")
      .defaultValue(5e7).atLeast(1.0);
  s.sectionList("sets", "named particle sets selected by region, for boundary conditions")
      .defaultValue("[]").documentedBy("set");
  return s;
}

Schema particleSetSchema() {
  Schema s("set", "A named particle set: the particles whose reference position lies in a region.");
  s.string("name", "name of the set").name();
  s.section("region", "region (type: box, cylinder, sphere)").documentedBy("box");
  return s;
}

Schema timeSchema() {
  Schema s("time", "Time control of the run.");
  s.real("start", "s", "start time").defaultValue(0.0).nonNegative();
  s.real("end", "s", "end time").positive();
  s.integer("max_steps", "stop after this many steps (0: no limit)").defaultValue(0).nonNegative();
  s.real("progress_every_seconds", "s", "wall-clock interval of progress lines on a terminal")
      .defaultValue(2.0).positive();
  return s;
}

Schema modulesSchema() {
  Schema s("modules", "Physics modules to run; each key is a registered module name.");
  for (const auto& name : ModuleRegistry::instance().names())
    s.section(name, "settings of the '" + name + "' module").optional().documentedBy(name);
  return s;
}

}  // namespace tlsph

namespace tlsph {
namespace {
// The framework's sections appear in `tlsph help` beside the registered objects.
[[maybe_unused]] const bool registeredCaseHelp = [] {
  auto& h = HelpIndex::instance();
  h.add({"case", "case", &caseSchema});
  h.add({"case", "material", &Body::materialSchema});
  h.add({"case", "body", &bodySchema});
  h.add({"case", "set", &particleSetSchema});
  h.add({"case", "time", &timeSchema});
  h.add({"case", "modules", &modulesSchema});
  h.add({"case", "output", &OutputManager::schema});
  return true;
}();
}  // namespace
}  // namespace tlsph

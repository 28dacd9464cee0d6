// libFuzzer target: the case-file reader and the whole scene set-up it drives. Any input must
// end in a clean InputError/SetupError or a valid simulation, never a crash, hang or sanitizer
// report. Bodies are capped at 2000 particles so that a valid large case is not a "hang".
#include <cstdint>
#include <string>

#include "framework/errors.hpp"
#include "framework/simulation.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    YAML::Node root = YAML::Load(text);
    if (root.IsMap() && root["bodies"] && root["bodies"].IsSequence())
      for (std::size_t i = 0; i < root["bodies"].size(); ++i)
        if (root["bodies"][i].IsMap()) root["bodies"][i]["max_particles"] = 2000;
    YAML::Emitter out;
    out << root;
    tlsph::Input in = tlsph::Input::loadString(out.c_str(), "fuzz.yaml");
    tlsph::Simulation sim(in);
  } catch (const tlsph::InputError&) {
  } catch (const tlsph::SetupError&) {
  } catch (const YAML::Exception&) {
    // Malformed YAML before it reaches tlsph: the real reader turns this into an InputError.
  }
  return 0;
}

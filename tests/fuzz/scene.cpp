// libFuzzer target for scene validation (scene/scene.hpp): the input is the text of a scene's
// file, XML (fuzz_scene) or YAML (fuzz_scene_yaml, HOOKE_FUZZ_SCENE_FILE="fuzz.yaml").
// readSceneParameters may refuse it only with InputError; a list it accepts must be valid against
// validSceneParameters as it stands, and hold only finite numbers outside the lists handed to
// Trilinos as they are, or the target aborts and libFuzzer reports the input.

#include "hooke/scene/scene.hpp"
#include "hooke/core/error.hpp"
#include "hooke/scene/scene_parameters.hpp"

#include <Teuchos_Array.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

namespace {

void require(bool promise) {
  if (!promise) std::abort();
}

/// Every number Hooke itself reads is finite; the Trilinos lists check their own.
void requireFinite(const Teuchos::ParameterList& list, const std::string& path) {
  for (auto it = list.begin(); it != list.end(); ++it) {
    const std::string& name = list.name(it);
    if (list.isSublist(name)) {
      const std::string key = path + name + "/";
      if (key != "Linear Solver/" && key != "Nonlinear Solver/NOX/")
        requireFinite(list.sublist(name), key);
    } else if (list.isType<double>(name)) {
      require(std::isfinite(list.get<double>(name)));
    } else if (list.isType<Teuchos::Array<double>>(name)) {
      for (const double v : list.get<Teuchos::Array<double>>(name)) require(std::isfinite(v));
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto params =
        hooke::readSceneParameters(text, HOOKE_FUZZ_SCENE_FILE, hooke::SceneOptions());
    requireFinite(*params, "");
    const auto& time = params->sublist("Time Integration");
    require(time.get<double>("Time Step") > 0 && time.get<int>("Number of Steps") >= 0);
    params->validateParameters(*hooke::validSceneParameters());
  } catch (const hooke::InputError&) {
    // Refused, with a message: what validation must do with a bad scene.
  }
  return 0;
}

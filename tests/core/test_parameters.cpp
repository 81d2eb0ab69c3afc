// The parameter contract: every key Hooke defines has a default, a doc string and a validator,
// and the keys outside checks rely on exist under their exact names.

#include "hooke/scene/scene.hpp"

#include <gtest/gtest.h>

#include <set>

namespace {

void expectDocumentedAndValidated(const Teuchos::ParameterList& list, const std::string& path,
                                  int& count) {
  // Trilinos validates these itself, with its own documentation.
  static const std::set<std::string> opaque = {"Linear Solver/", "Nonlinear Solver/NOX/"};
  for (auto it = list.begin(); it != list.end(); ++it) {
    const std::string key = path + list.name(it);
    const auto& entry = list.entry(it);
    EXPECT_FALSE(entry.docString().empty()) << key << " has no doc string";
    if (entry.isList()) {
      if (!opaque.count(key + "/"))
        expectDocumentedAndValidated(list.sublist(list.name(it)), key + "/", count);
      continue;
    }
    EXPECT_FALSE(entry.validator().is_null()) << key << " has no validator";
    ++count;
  }
}

TEST(Parameters, EveryKeyHasADefaultADocStringAndAValidator) {
  int count = 0;
  expectDocumentedAndValidated(*hooke::validSceneParameters(), "", count);
  EXPECT_GT(count, 30);
}

TEST(Parameters, ContractKeysExist) {
  const auto valid = hooke::validSceneParameters();
  for (const char* key : {"Vertex File", "Spring File", "Node Mass", "Mass File", "Velocity File"})
    EXPECT_TRUE(valid->sublist("Scene").isParameter(key)) << key;
  EXPECT_TRUE(valid->sublist("Scene").isSublist("Generator"));
  for (const char* key : {"Method", "Time Step", "Number of Steps"})
    EXPECT_TRUE(valid->sublist("Time Integration").isParameter(key)) << key;
  for (const char* key : {"Relative Tolerance", "Absolute Tolerance", "Maximum Iterations"})
    EXPECT_TRUE(valid->sublist("Nonlinear Solver").isParameter(key)) << key;
  EXPECT_TRUE(valid->sublist("Nonlinear Solver").isSublist("NOX"));
  EXPECT_DOUBLE_EQ(valid->sublist("Nonlinear Solver").get<double>("Relative Tolerance"), 1e-10);
  for (const char* key : {"Positions File", "Velocities File", "Summary File", "VTK Every"})
    EXPECT_TRUE(valid->sublist("Output").isParameter(key)) << key;
  EXPECT_TRUE(valid->isSublist("Linear Solver"));
}

}  // namespace

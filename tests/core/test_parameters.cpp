// The parameter contract: every key Hooke defines has a default, a doc string and a validator,
// and the keys outside checks rely on exist under their exact names; YAML writes and reads the
// same lists as XML.

#include "hooke/io/parameter_text.hpp"
#include "hooke/scene/scene.hpp"
#include "hooke/scene/scene_parameters.hpp"

#include <gtest/gtest.h>

#include <set>
#include <sstream>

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

/// Every parameter of `expected` is in `actual` with the same type and value, and `actual`
/// has nothing else, but for the empty arrays `missing` lists.
void expectSameList(const Teuchos::ParameterList& expected, const Teuchos::ParameterList& actual,
                    const std::string& path, std::set<std::string>& missing) {
  for (auto it = expected.begin(); it != expected.end(); ++it) {
    const std::string& name = expected.name(it);
    const std::string key = path + name;
    if (!actual.isParameter(name)) {
      EXPECT_TRUE(missing.erase(key)) << key << " is missing";
      continue;
    }
    const auto& entry = expected.entry(it);
    ASSERT_EQ(entry.isList(), actual.isSublist(name)) << key;
    if (entry.isList()) {
      expectSameList(expected.sublist(name), actual.sublist(name), key + "/", missing);
      continue;
    }
    const auto& got = actual.getEntry(name);
    EXPECT_EQ(entry.getAny(false).typeName(), got.getAny(false).typeName()) << key;
    EXPECT_TRUE(entry.getAny(false) == got.getAny(false))
        << key << ": " << entry.getAny(false) << " read back as " << got.getAny(false);
  }
  for (auto it = actual.begin(); it != actual.end(); ++it)
    EXPECT_TRUE(expected.isParameter(actual.name(it))) << path + actual.name(it) << " is extra";
}

/// The keys of `list` whose default is an empty array.
void collectEmptyArrays(const Teuchos::ParameterList& list, const std::string& path,
                        std::set<std::string>& keys) {
  for (auto it = list.begin(); it != list.end(); ++it) {
    const std::string key = path + list.name(it);
    if (list.entry(it).isList())
      collectEmptyArrays(list.sublist(list.name(it)), key + "/", keys);
    else if ((list.isType<Teuchos::Array<int>>(list.name(it)) &&
              list.get<Teuchos::Array<int>>(list.name(it)).empty()) ||
             (list.isType<Teuchos::Array<double>>(list.name(it)) &&
              list.get<Teuchos::Array<double>>(list.name(it)).empty()) ||
             (list.isType<Teuchos::Array<std::string>>(list.name(it)) &&
              list.get<Teuchos::Array<std::string>>(list.name(it)).empty()))
      keys.insert(key);
  }
}

TEST(Parameters, EveryDefaultReadsBackFromYaml) {
  const auto valid = hooke::documentedSceneParameters();
  std::ostringstream yaml;
  hooke::io::writeYaml(*valid, yaml);
  const auto parsed = hooke::io::parseParameterText(yaml.str(), "valid.yaml");
  EXPECT_EQ(parsed.rootName, "Hooke");
  // Teuchos's YAML cannot write an empty array (it reads an array's type off its elements).
  std::set<std::string> missing;
  std::istringstream lines(yaml.str());
  for (std::string line; std::getline(lines, line);)
    if (line.find(": []  (empty; leave the key out)") != std::string::npos) missing.insert(line);
  EXPECT_FALSE(missing.empty());
  std::set<std::string> emptyArrays;
  collectEmptyArrays(*valid, "", emptyArrays);
  EXPECT_EQ(missing.size(), emptyArrays.size());
  expectSameList(*valid, *parsed.params, "", emptyArrays);
  EXPECT_TRUE(emptyArrays.empty());
}

TEST(Parameters, AYamlSceneReadsAsItsXml) {
  const std::string xml = R"xml(<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <ParameterList name="Generator">
      <Parameter name="Type" type="string" value="Cloth"/>
      <Parameter name="Nodes X" type="int" value="4"/>
      <Parameter name="Stiffness" type="double" value="2000"/>
    </ParameterList>
    <Parameter name="Node Mass" type="double" value="1"/>
    <ParameterList name="Effects">
      <ParameterList name="Gravity">
        <Parameter name="Acceleration" type="Array(double)" value="{0, -9.81, 0}"/>
      </ParameterList>
      <ParameterList name="Pinned Nodes">
        <Parameter name="Nodes" type="Array(int)" value="{0, 3}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="VTK Name" type="string" value="cloth: 'a' run"/>
  </ParameterList>
  <ParameterList name="Linear Solver">
    <Parameter name="Preconditioner Type" type="string" value="Ifpack2"/>
    <ParameterList name="Preconditioner Types">
      <ParameterList name="Ifpack2">
        <ParameterList name="Ifpack2 Settings">
          <Parameter name="relaxation: damping factor" type="double" value="1"/>
        </ParameterList>
      </ParameterList>
    </ParameterList>
  </ParameterList>
</ParameterList>
)xml";
  // Integers where numbers belong (2000, 1, [0, ...], in Ifpack2's list too), a quoted string,
  // comments.
  const std::string yaml = R"(%YAML 1.1
---
Hooke:  # any name
  Scene:
    Generator:
      Type: Cloth
      Nodes X: 4
      Stiffness: 2000
    Node Mass: 1
    Effects:
      Gravity:
        Acceleration: [0, -9.81, 0]
      Pinned Nodes:
        Nodes: [0, 3]
  Output:
    VTK Name: "cloth: 'a' run"
  Linear Solver:
    Preconditioner Type: Ifpack2
    Preconditioner Types:
      Ifpack2:
        Ifpack2 Settings:
          "relaxation: damping factor": 1
...
)";
  const auto fromXml = hooke::readSceneParameters(xml, "scene.xml", hooke::SceneOptions());
  const auto fromYaml = hooke::readSceneParameters(yaml, "scene.yaml", hooke::SceneOptions());
  std::set<std::string> none;
  expectSameList(*fromXml, *fromYaml, "", none);
}

}  // namespace

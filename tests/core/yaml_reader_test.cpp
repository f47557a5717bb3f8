// The located YAML reader (src/core/yaml_reader.*): every getter and key check fails at the offending node's
// FILE:LINE:COL, and nodes from --set overrides are reported as such.
#include "src/core/yaml_reader.hpp"

#include <gtest/gtest.h>

#include <string>

#include "src/core/input_error.hpp"

namespace hw {
namespace {

/// Runs `f`, which must throw InputError, and returns the error.
template <class F>
InputError error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return InputError("", 0, 0, "");
}

void expect_at(const InputError& e, const std::string& file, int line, int col, const std::string& words) {
  EXPECT_EQ(e.file(), file) << e.what();
  EXPECT_EQ(e.line(), line) << e.what();
  EXPECT_EQ(e.col(), col) << e.what();
  EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
}

}  // namespace

TEST(YamlReader, LoadYamlLocatesASyntaxError) {
  const InputError e = error_of([] { load_yaml("a: 1\nb: [1, 2\n", "s.yaml"); });
  EXPECT_EQ(e.file(), "s.yaml");
  EXPECT_GE(e.line(), 2) << e.what();
  EXPECT_NE(std::string(e.what()).find("YAML syntax error"), std::string::npos) << e.what();
}

TEST(YamlReader, FailNamesTheNodesLineAndColumn) {
  const YAML::Node root = load_yaml("a: 1\nsec:\n  key: [1, 2]\n", "f.yaml");
  const YamlReader rd("f.yaml");
  expect_at(error_of([&] { rd.fail(root["sec"]["key"], "bad"); }), "f.yaml", 3, 8, "bad");
  EXPECT_EQ(rd.line(root["sec"]["key"]), 3);
  EXPECT_EQ(rd.col(root["sec"]["key"]), 8);
  EXPECT_FALSE(rd.from_cli(root["a"]));
}

TEST(YamlReader, CheckKeysNamesTheUnknownKeyAndListsTheKnownOnes) {
  const YAML::Node root = load_yaml("sec: {size: 1, sise: 2}\n", "f.yaml");
  const YamlReader rd("f.yaml");
  const InputError e = error_of([&] { rd.check_keys(root["sec"], {"size", "wrap"}, "'sec'"); });
  expect_at(e, "f.yaml", 1, 16, "unknown key 'sise' in 'sec' (known: size, wrap)");
  rd.check_keys(root["sec"], {"size", "sise"}, "'sec'");  // all known: no error
}

TEST(YamlReader, CheckKeysRejectsADuplicateKeyAtItsSecondPlace) {
  const YAML::Node root = load_yaml("sec:\n  size: 1\n  size: 2\n", "f.yaml");
  const YamlReader rd("f.yaml");
  expect_at(error_of([&] { rd.check_keys(root["sec"], {"size"}, "'sec'"); }), "f.yaml", 3, 3,
            "duplicate key 'size' in 'sec'");
}

TEST(YamlReader, RequireMap) {
  const YAML::Node root = load_yaml("sec: 3\n", "f.yaml");
  const YamlReader rd("f.yaml");
  expect_at(error_of([&] { rd.require_map(root["sec"], "sec"); }), "f.yaml", 1, 6, "'sec' must be a map");
}

TEST(YamlReader, NumbersAreFiniteUnlessInfinityIsAllowed) {
  const YAML::Node r = load_yaml("a: 2.5\nb: abc\nc: .nan\nd: .inf\ne: [1]\n", "f.yaml");
  const YamlReader rd("f.yaml");
  EXPECT_EQ(rd.number(r["a"], "a"), 2.5);
  expect_at(error_of([&] { rd.number(r["b"], "b"); }), "f.yaml", 2, 4, "'b' must be a number, got 'abc'");
  expect_at(error_of([&] { rd.number(r["c"], "c", true); }), "f.yaml", 3, 4, "'c' must be a finite number");
  expect_at(error_of([&] { rd.number(r["d"], "d"); }), "f.yaml", 4, 4, "'d' must be a finite number");
  EXPECT_TRUE(std::isinf(rd.number(r["d"], "d", true)));
  expect_at(error_of([&] { rd.number(r["e"], "e"); }), "f.yaml", 5, 4, "'e' must be a number");
}

TEST(YamlReader, PositiveIntegerBooleanString) {
  const YAML::Node r = load_yaml("z: 0\ni: 7\nf: 7.5\nb: yes\nn: maybe\nl: [a]\n", "f.yaml");
  const YamlReader rd("f.yaml");
  expect_at(error_of([&] { rd.positive(r["z"], "z"); }), "f.yaml", 1, 4, "'z' must be positive, got 0");
  EXPECT_EQ(rd.integer(r["i"], "i", 0, 10), 7);
  expect_at(error_of([&] { rd.integer(r["i"], "i", 0, 6); }), "f.yaml", 2, 4, "'i' = 7 is outside [0, 6]");
  expect_at(error_of([&] { rd.integer(r["f"], "f", 0, 10); }), "f.yaml", 3, 4, "'f' must be an integer, got 7.5");
  EXPECT_TRUE(rd.boolean(r["b"], "b"));
  expect_at(error_of([&] { rd.boolean(r["n"], "n"); }), "f.yaml", 5, 4, "'n' must be true or false, got 'maybe'");
  EXPECT_EQ(rd.string(r["n"], "n"), "maybe");
  expect_at(error_of([&] { rd.string(r["l"], "l"); }), "f.yaml", 6, 4, "'l' must be a string");
}

TEST(YamlReader, CellsMustLieInTheGrid) {
  const YAML::Node r = load_yaml("a: [3, 1]\nb: [3, 4]\nc: [1]\n", "f.yaml");
  const YamlReader rd("f.yaml");
  const Cell c = rd.cell(r["a"], "a", 4, 2);
  EXPECT_EQ(c.i, 3);
  EXPECT_EQ(c.j, 1);
  expect_at(error_of([&] { rd.cell(r["b"], "b", 4, 2); }), "f.yaml", 2, 4, "'b' = [3, 4] is outside the 4x2 grid");
  rd.cell(r["b"], "b", 5);  // square 5x5: inside
  expect_at(error_of([&] { rd.cell(r["c"], "c", 4); }), "f.yaml", 3, 4, "'c' must be a cell [i, j]");
}

TEST(YamlReader, ParamsFlattensNestedMapsWithTheirPlaces) {
  const YAML::Node r = load_yaml("p:\n  name: x\n  a: 1\n  on: true\n  sub: {b: .inf}\n", "f.yaml");
  const YamlReader rd("f.yaml");
  ParamSet ps;
  rd.params(r["p"], "", ps, {"name"});
  ASSERT_EQ(ps.values.size(), 3u);
  EXPECT_EQ(ps.values.at("a").value, 1.0);  // "1" is a number, not the boolean true
  EXPECT_EQ(ps.values.at("a").line, 3);
  EXPECT_EQ(ps.values.at("a").col, 6);
  EXPECT_EQ(ps.values.at("on").value, 1.0);
  EXPECT_TRUE(std::isinf(ps.values.at("sub.b").value));
  EXPECT_EQ(ps.values.count("name"), 0u);
  const YAML::Node bad = load_yaml("p: {a: [1]}\n", "f.yaml");
  expect_at(error_of([&] { rd.params(bad["p"], "", ps, {}); }), "f.yaml", 1, 8, "'a' must be a number");
}

TEST(YamlReader, NodesFromTheCommandLineAreReportedAsSuch) {
  YAML::Node root = load_yaml("a: 1\n", "f.yaml");
  root["b"] = YAML::Load("abc");  // as a --set override adds it
  const YamlReader plain("f.yaml");
  const YamlReader with_cli("f.yaml", {root["b"]});
  // The override's own marks point into the override text: it must not be reported at a place in the file.
  const InputError e = error_of([&] { with_cli.number(root["b"], "b"); });
  EXPECT_EQ(e.file(), "f.yaml (--set)") << e.what();
  EXPECT_EQ(e.line(), 0) << e.what();
  EXPECT_TRUE(with_cli.from_cli(root["b"]));
  EXPECT_EQ(with_cli.line(root["b"]), 0);
  EXPECT_FALSE(with_cli.from_cli(root["a"]));
  EXPECT_EQ(with_cli.line(root["a"]), 1);
  // A node without any place (made by the program) counts as command line only for a reader with overrides.
  const YAML::Node made(YAML::NodeType::Map);
  EXPECT_TRUE(with_cli.from_cli(made));
  EXPECT_FALSE(plain.from_cli(made));
  const InputError p = error_of([&] { plain.fail(made, "msg"); });
  EXPECT_EQ(p.file(), "f.yaml");
  EXPECT_EQ(p.line(), 0);
  EXPECT_STREQ(p.what(), "f.yaml: msg");
}

}  // namespace hw

// The YAML reader's checks of a whole input before any key is read (scenarios/yaml_input.hpp, core/input_file.hpp):
// one document, no tags, numbers written plain, an open quote reported at yaml-cpp's own position, the size and
// node limits, a directory refused by name; and the scenario's time limit and the stack's start after the tare.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/input_file.hpp"
#include "scenarios/scenario.hpp"
#include "scenarios/yaml_input.hpp"

namespace stc::scenario {
namespace {

/// The message of the YamlError parse_scenario throws for `text` (a failure when it throws none).
std::string refusal(const std::string& text) {
  try {
    (void)parse_scenario(text, "s.yaml");
  } catch (const YamlError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return "";
}

const std::string kHead = "name: t\nduration_s: 2\n";

TEST(InputLimits, ASecondDocumentIsRefusedAtItsLine) {
  // At its "---" marker.
  EXPECT_NE(refusal(kHead + "---\nname: u\n").find("s.yaml:3:1: a second YAML document"), std::string::npos);
}

TEST(InputLimits, TagsAreRefusedAndNumbersArePlain) {
  EXPECT_NE(refusal(kHead + "seed: !!str 4\n").find("s.yaml:3:7: the tag 'tag:yaml.org,2002:str' is not accepted"),
            std::string::npos);
  EXPECT_NE(refusal(kHead + "seed: !big 4\n").find("s.yaml:3:7: the tag '!big'"), std::string::npos);
  EXPECT_NE(refusal("name: t\nduration_s: '2'\n").find("s.yaml:2:13: duration_s: expected a finite number, got '2'"),
            std::string::npos);
  EXPECT_NE(refusal(kHead + "seed: \"4\"\n").find("seed: expected an integer"), std::string::npos);
  // A quoted string stays a string where one is expected.
  EXPECT_EQ(parse_scenario(kHead + "description: \"4.0\"\n", "s.yaml").description, "4.0");
}

TEST(InputLimits, AnOpenQuoteIsASyntaxErrorAtTheScalar) {
  // Without the check, yaml-cpp takes the rest of the file into the string and duration_s is "missing".
  const std::string e = refusal("name: t\ndescription: \"abc\nduration_s: 2\n");
  EXPECT_NE(e.find("s.yaml:3:14: illegal EOF in scalar"), std::string::npos) << e;
  EXPECT_NE(refusal("name: t\nduration_s: 2\ndescription: 'abc\n").find("illegal EOF in scalar"), std::string::npos);
  // Quotes that close are unaffected, final newlines or not.
  EXPECT_EQ(parse_scenario("name: t\nduration_s: 2\ndescription: \"a 'b'\"\n\n\n", "s.yaml").description, "a 'b'");
}

TEST(InputLimits, TextOverTheSizeLimitIsRefusedAtOnce) {
  const std::string big = kHead + std::string(kYamlMaxBytes, '#');
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_NE(refusal(big).find("bytes; expected at most 1048576 bytes"), std::string::npos);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 1.0);
}

TEST(InputLimits, AnAliasBombIsRefusedByItsNodeCount) {
  // Each level lists the previous one 10 times: 10^7 nodes reached from a few hundred bytes.
  std::string y = kHead + "family: x\nl0: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n";
  for (int i = 1; i <= 7; ++i) {
    y += "l" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) y += (k ? ", *a" : "*a") + std::to_string(i - 1);
    y += "]\n";
  }
  EXPECT_NE(refusal(y).find("more than 1000000 nodes"), std::string::npos);
}

TEST(InputLimits, ADirectoryOrAMissingFileIsNamedWithItsArgument) {
  const auto dir = std::filesystem::temp_directory_path() / "stc_input_limits_dir.yaml";
  std::filesystem::create_directories(dir);
  try {
    (void)load_scenario(dir.string());
    ADD_FAILURE() << "a directory was read";
  } catch (const InputError& e) {
    EXPECT_EQ(e.param(), "scenario");
    EXPECT_NE(e.message().find("is a directory; expected a file"), std::string::npos) << e.what();
  }
  try {
    (void)YamlNode::load_file("/nonexistent/model.yaml", nullptr, "model");
    ADD_FAILURE() << "a missing file was read";
  } catch (const InputError& e) {
    EXPECT_EQ(e.param(), "model");
    EXPECT_NE(e.message().find("no such file"), std::string::npos) << e.what();
  }
  std::filesystem::remove(dir);
}

TEST(InputLimits, AFileOverTheLimitIsRefusedBeforeItIsRead) {
  const auto p = std::filesystem::temp_directory_path() / "stc_input_limits_big.yaml";
  {
    std::ofstream o(p, std::ios::binary);
    o << kHead << std::string(kYamlMaxBytes, '#');
  }
  try {
    (void)load_scenario(p.string());
    ADD_FAILURE() << "a 1 MiB + file was read";
  } catch (const InputError& e) {
    EXPECT_EQ(e.param(), "scenario");
    EXPECT_NE(e.message().find(std::to_string(kHead.size() + kYamlMaxBytes) + " bytes; expected at most 1048576"),
              std::string::npos) << e.what();
  }
  std::filesystem::remove(p);
}

TEST(InputLimits, TimesBeyondAnyRunAreRefusedAtTheirEntry) {
  const std::string ramp = "ramp_program: {type: steps, steps: [[0, 17], [1e17, 19]]}\n";
  EXPECT_NE(refusal(kHead + ramp).find("ramp_program.steps[1]: 1e+17 s is beyond any run"), std::string::npos);
  EXPECT_NE(refusal(kHead + "x_des: {steps: [[0, 12], [600.5, 14]]}\n").find("x_des.steps[1]: 600.5 s is beyond"),
            std::string::npos);
  // 600 s, the longest run, is a time; after this run's end it simply never comes.
  const Scenario s = parse_scenario(kHead + "ramp_program: {type: steps, steps: [[0, 17], [600, 19]]}\n", "s.yaml");
  EXPECT_EQ(s.ramp.back(), (std::pair<double, double>{600.0, 19.0}));
}

TEST(InputLimits, TheStackCannotCloseInsideTheTare) {
  const std::string y = "name: t\nduration_s: 3\nrun_sequence: {tare_s: 0.5}\nx_des: {steps: [[0, 12]]}\n"
                        "controller: {mode: stack, start_s: 0.2, file: " STC_SOURCE_DIR
                        "/validation/regress/controller.yaml}\n";
  const std::string e = refusal(y);
  EXPECT_NE(e.find("s.yaml:5:"), std::string::npos) << e;
  EXPECT_NE(e.find("controller.start_s: 0.2 is out of range; expected the end of the tare (0.5 s) <= start_s"),
            std::string::npos) << e;
}

TEST(YamlNodeFail, LocatesAPathBelowTheMapAtItsDeepestPartInTheFile) {
  // The checks made after reading (a template's, a stack's) name a path, not a key; the error points at it.
  const YamlNode n = YamlNode::parse("top:\n  a: 1\n  list:\n    - {x: 1}\n    - {x: 2, y: 3}\n", "f.yaml").child("top");
  auto where = [&](const std::string& path) {
    try {
      n.fail(path, "bad");
    } catch (const YamlError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(where("a").find("f.yaml:2:6: top.a: bad"), std::string::npos) << where("a");
  EXPECT_NE(where("list[1].y").find("f.yaml:5:17: top.list[1].y: bad"), std::string::npos) << where("list[1].y");
  EXPECT_NE(where("list[1]").find("f.yaml:5:7: top.list[1]: bad"), std::string::npos) << where("list[1]");
  // Where the file stops short of the path: at the deepest part it has, named in full.
  EXPECT_NE(where("list[1].z").find("f.yaml:5:7: top.list[1].z: bad"), std::string::npos) << where("list[1].z");
  EXPECT_NE(where("list[7].x").find("f.yaml:4:5: top.list[7].x: bad"), std::string::npos) << where("list[7].x");
  EXPECT_NE(where("nothing.here").find("f.yaml:2:3: top.nothing.here: bad"), std::string::npos) << where("nothing.here");
  EXPECT_NE(where("list[x]").find("f.yaml:4:5: top.list[x]: bad"), std::string::npos) << where("list[x]");
}

}  // namespace
}  // namespace stc::scenario

// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Hostile scenario text: inputs built to exhaust the parser (key paths of
// tens of thousands of parts, values nested thousands deep, files that never
// end, names a megabyte long, absurd counts of groups). Each must be refused
// quickly with a diagnostic naming the file and line, never crash or hang.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "scenario/parse.h"

namespace debond {
namespace {

namespace fs = std::filesystem;

const std::string kBadDir = std::string(DEBOND_SCENARIO_TEST_DIR) + "/bad/";

std::string allErrors(const ParseResult& r) {
  std::string out;
  for (const Diagnostic& d : r.errors) out += "  " + formatDiagnostic(d).substr(0, 300) + "\n";
  return out;
}

/// A scratch folder under the temp folder, removed at the end of the test.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    m_path = fs::temp_directory_path() /
             ("debond_hostile_" + std::to_string(::getpid()) + "_" + info->name());
    fs::create_directories(m_path);
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(m_path, ec);
  }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(m_path / name, std::ios::binary) << text;
    return (m_path / name).string();
  }
  fs::path path() const { return m_path; }

 private:
  fs::path m_path;
};

std::string repeat(const std::string& s, std::size_t n) {
  std::string out;
  out.reserve(s.size() * n);
  for (std::size_t i = 0; i < n; ++i) out += s;
  return out;
}

/// True when some diagnostic is at `file`:`line` and has `fragment` in its message.
bool has(const ParseResult& r, const std::string& file, int line, const std::string& fragment) {
  return std::any_of(r.errors.begin(), r.errors.end(), [&](const Diagnostic& d) {
    return d.file == file && d.line == line && d.message.find(fragment) != std::string::npos;
  });
}

TEST(ScenarioHostile, DeepDottedKeyIsRefusedBeforeParsing) {
  ScratchDir dir;
  const std::string path =
      dir.write("deep.toml", "name = \"x\"\n" + repeat("a.", 100000) + "a = 1\n");
  const ParseResult r = parseScenario(path, {});
  EXPECT_FALSE(r.scenario);
  ASSERT_EQ(r.errors.size(), 1u) << allErrors(r);
  EXPECT_TRUE(has(r, path, 2, "a key path has more than 64 parts")) << allErrors(r);
}

TEST(ScenarioHostile, DeepTableHeaderIsRefusedBeforeParsing) {
  ScratchDir dir;
  const std::string path =
      dir.write("deep.toml", "# a comment . . .\n\n[" + repeat("a.", 50000) + "a]\nx = 1\n");
  const ParseResult r = parseScenario(path, {});
  ASSERT_EQ(r.errors.size(), 1u) << allErrors(r);
  EXPECT_TRUE(has(r, path, 3, "more than 64 parts")) << allErrors(r);
  EXPECT_EQ(r.errors[0].column, 2 * 64 + 1);  // the dot that starts the 65th part
}

TEST(ScenarioHostile, DeepNestingIsRefusedBeforeParsing) {
  ScratchDir dir;
  // Arrays inside arrays, and inline tables whose dotted keys add to the depth.
  const std::string arrays = dir.write("arrays.toml", "x = " + repeat("[", 20000) + "\n");
  const ParseResult a = parseScenario(arrays, {});
  EXPECT_TRUE(has(a, arrays, 1, "nest deeper than 128 levels")) << allErrors(a);
  const std::string key = repeat("b.", 40) + "b";
  std::string text = "\nx = { ";
  for (int level = 0; level < 4; ++level) text += key + " = { ";
  text += "y = 1" + repeat(" }", 5) + "\n";
  const std::string tables = dir.write("tables.toml", text);
  const ParseResult t = parseScenario(tables, {});
  EXPECT_TRUE(has(t, tables, 2, "nest deeper than 128 levels")) << allErrors(t);
}

TEST(ScenarioHostile, KeysAndStringsWithinTheLimitsAreNotRefused) {
  ScratchDir dir;
  // 64 parts is allowed; dots, brackets and '#' inside strings do not count.
  const std::string path =
      dir.write("ok.toml", repeat("a.", 63) + "a = 1\n" + "s = \"" + repeat("x.[{#", 1000) +
                               "\\\"\"\nt = '''\n" + repeat("[.", 1000) +
                               "\n'''\nu = " + repeat("[", 100) + repeat("]", 100) + "\n");
  const ParseResult r = parseScenario(path, {});
  for (const Diagnostic& d : r.errors) {
    EXPECT_EQ(d.message.find("more than 64 parts"), std::string::npos) << allErrors(r);
    EXPECT_EQ(d.message.find("nest deeper"), std::string::npos) << allErrors(r);
  }
  EXPECT_TRUE(std::any_of(r.errors.begin(), r.errors.end(), [](const Diagnostic& d) {
    return d.key == "a";
  })) << allErrors(r);  // the deep key reached the validation: unknown key 'a'
}

TEST(ScenarioHostile, DeepOverrideIsRefused) {
  const std::string path = kBadDir + "common/base.toml";
  const ParseResult value = parseScenario(path, {"world.thickness=" + repeat("[", 50000)});
  EXPECT_TRUE(has(value, "<command line>", 1, "nest deeper than 128 levels")) << allErrors(value);
  const ParseResult key = parseScenario(path, {"", repeat("a.", 50000) + "a=1"});
  EXPECT_TRUE(std::any_of(key.errors.begin(), key.errors.end(), [](const Diagnostic& d) {
    return d.file == "<command line>" && d.line == 2;
  })) << allErrors(key);
}

TEST(ScenarioHostile, DeviceAsScenarioIsRefused) {
  // /dev/zero never ends: it must be refused without reading it.
  const ParseResult r = parseScenario("/dev/zero", {});
  ASSERT_EQ(r.errors.size(), 1u) << allErrors(r);
  EXPECT_EQ(r.errors[0].file, "/dev/zero");
  EXPECT_NE(r.errors[0].message.find("'/dev/zero' is not a regular file"), std::string::npos)
      << allErrors(r);
}

TEST(ScenarioHostile, FifoIncludeIsRefusedAtTheInclude) {
  ScratchDir dir;
  ASSERT_EQ(::mkfifo((dir.path() / "pipe.toml").c_str(), 0600), 0);
  const std::string path = dir.write("top.toml", "name = \"x\"\ninclude = [\"" + kBadDir +
                                                     "common/base.toml\",\n"
                                                     "  \"pipe.toml\"]\n");
  const ParseResult r = parseScenario(path, {});
  ASSERT_EQ(r.errors.size(), 1u) << allErrors(r);
  EXPECT_TRUE(
      has(r, path, 3,
          "include file '" + (dir.path() / "pipe.toml").string() + "' is not a regular file"))
      << allErrors(r);
  EXPECT_EQ(r.errors[0].key, "include");
}

TEST(ScenarioHostile, OversizedFileIsRefused) {
  ScratchDir dir;
  const std::string path = dir.write("big.toml", "name = \"x\"\n");
  fs::resize_file(path, (std::uintmax_t(16) << 20) + 1);  // sparse: no 16 MiB written
  const ParseResult r = parseScenario(path, {});
  ASSERT_EQ(r.errors.size(), 1u) << allErrors(r);
  EXPECT_NE(r.errors[0].message.find("may have at most 16 MiB"), std::string::npos) << allErrors(r);
  EXPECT_EQ(r.errors[0].file, path);
}

TEST(ScenarioHostile, SpecimenFileMustBeARegularFile) {
  ScratchDir dir;
  const std::string path = dir.write("top.toml",
                                     "[specimen]\nkind = \"file\"\n"
                                     "file = \"/dev/zero\"\n[stop]\nsteps = 1\n");
  const ParseResult r = parseScenario(path, {});
  EXPECT_TRUE(has(r, path, 3, "specimen file '/dev/zero' is not a regular file")) << allErrors(r);
}

TEST(ScenarioHostile, HugeNamesAreNeitherComparedNorEchoedWhole) {
  ScratchDir dir;
  const std::string mib(std::size_t(1) << 20, 'g');
  const std::string path = dir.write(
      "top.toml", "include = [\"" + kBadDir + "common/base.toml\"]\n" + std::string(1 << 20, 'k') +
                      " = 1\n[[group]]\nname = \"" + mib +
                      "\"\nmaterial = \"glass\"\n"
                      "region = { shape = \"rectangle\", min = [0, 0], max = [1e-6, 1e-6] }\n"
                      "[[bonds.rule]]\ngroups = [\"" +
                      std::string(1 << 20, 'q') +
                      "\", \"fibre\"]\nmodel = \"contact_bond\"\nmodulus = 1e9\n"
                      "tensile_strength = 1\nshear_strength = 1\n");
  const auto start = std::chrono::steady_clock::now();
  const ParseResult r = parseScenario(path, {});
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 5.0);  // an edit distance of two 1 MiB names would take hours
  ASSERT_EQ(r.errors.size(), 2u) << allErrors(r);
  EXPECT_TRUE(has(r, path, 2, "unknown key 'kkkk")) << allErrors(r);
  EXPECT_TRUE(has(r, path, 8, "(1048576 characters)")) << allErrors(r);  // the rule's group
  for (const Diagnostic& d : r.errors) EXPECT_LT(formatDiagnostic(d).size(), 600u) << allErrors(r);
}

TEST(ScenarioHostile, AbsurdGroupCountsAreRefusedAtTheFirstEntryBeyondTheLimit) {
  ScratchDir dir;
  // 20 000 groups would fill a 20 000 x 20 000 contact-law table.
  std::string text = "include = [\"" + kBadDir + "common/base.toml\"]\n";  // fibre, matrix
  for (int g = 0; g < 20000; ++g)
    text += "[[group]]\nname = \"g" + std::to_string(g) +
            "\"\nmaterial = \"glass\"\nregion = { shape = \"rectangle\", min = [0, 0], "
            "max = [1e-6, 1e-6] }\n";
  const std::string path = dir.write("groups.toml", text);
  const auto start = std::chrono::steady_clock::now();
  const ParseResult r = parseScenario(path, {});
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10.0);
  ASSERT_EQ(r.errors.size(), 1u) << allErrors(r);
  // The including file's 20 000 come after base.toml's 2: entry 257 is g254,
  // whose [[group]] header is at line 2 + 4 * 254.
  EXPECT_TRUE(has(r, path, 2 + 4 * 254, "a scenario may have at most 256 groups")) << allErrors(r);
  EXPECT_EQ(r.errors[0].key, "group[256]");

  std::string materials = "include = [\"" + kBadDir + "common/base.toml\"]\n";  // glass
  for (int m = 0; m < 300; ++m)
    materials += "[[material]]\nname = \"m" + std::to_string(m) + "\"\ncontact_modulus = 1e9\n";
  const std::string mpath = dir.write("materials.toml", materials);
  const ParseResult rm = parseScenario(mpath, {});
  ASSERT_EQ(rm.errors.size(), 1u) << allErrors(rm);
  EXPECT_TRUE(has(rm, mpath, 2 + 3 * 255, "at most 256 materials")) << allErrors(rm);
}

TEST(ScenarioHostile, IncludesCanBeRefused) {
  // The fuzzer's mode: text that names other files reads none of them.
  ScratchDir dir;
  const std::string path = dir.write("top.toml", "name = \"x\"\ninclude = [\"/etc/passwd\"]\n");
  ParseOptions options;
  options.allowIncludes = false;
  const ParseResult r = parseScenario(path, {}, options);
  EXPECT_TRUE(has(r, path, 2, "includes are not read here ('/etc/passwd')")) << allErrors(r);
  for (const Diagnostic& d : r.errors) EXPECT_EQ(d.file, path) << allErrors(r);
}

}  // namespace
}  // namespace debond

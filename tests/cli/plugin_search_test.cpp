// The CLI finds every model in plugin libraries at run time: a copy of the build without a
// plugin loses exactly that plugin's types, and says which plugin provides a missing name.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "cli_support.hpp"

namespace quicksand::test {
namespace {

namespace fs = std::filesystem;
using ::testing::ContainsRegex;
using ::testing::HasSubstr;
using ::testing::Not;

const fs::path build_root = QUICKSAND_BUILD_ROOT;
const fs::path plugin_subdir = "lib/quicksand/plugins";

// Copies the build's bin/, lib/ and share/ to `dest`, leaving out the plugins named in `skip`
// ("*": all of them).
void copy_install(const fs::path& dest, const std::vector<std::string>& skip) {
  fs::create_directories(dest / "bin");
  fs::create_directories(dest / plugin_subdir);
  fs::copy_file(cli(), dest / "bin/quicksand");
  for (const auto& e : fs::directory_iterator(build_root / "lib"))
    if (e.path().filename().string().starts_with("libquicksand_core.so"))
      fs::copy(e.path(), dest / "lib" / e.path().filename(), fs::copy_options::copy_symlinks);
  for (const auto& e : fs::directory_iterator(build_root / plugin_subdir)) {
    const auto name = e.path().filename().string();
    bool skipped = false;
    for (const auto& s : skip) skipped |= s == "*" || name == "libquicksand_" + s + ".so";
    if (!skipped) fs::copy_file(e.path(), dest / plugin_subdir / name);
  }
  fs::copy(build_root / "share", dest / "share", fs::copy_options::recursive);
}

// Runs the copied CLI with an empty QUICKSAND_PLUGIN_PATH unless one is given.
Outcome run_copy(const TempDir& dir, const std::string& args, const std::string& plugin_path = "") {
  const std::string env = plugin_path.empty() ? "env -u QUICKSAND_PLUGIN_PATH " : "env QUICKSAND_PLUGIN_PATH='" + plugin_path + "' ";
  return run_shell(env + (dir.path() / "install/bin/quicksand").string() + " " + args, dir.path());
}

TEST(PluginSearch, ARemovedBuiltInPluginIsNamedWhenItsTypeIsUsed) {
  TempDir dir("search");
  copy_install(dir.path() / "install", {"template"});
  dir.write("case.json", small_case());
  const auto o = run_copy(dir, "run case.json", (dir.path() / "extra").string());
  EXPECT_EQ(o.exit_code, 2);
  // The folders searched, in order: the copy's own, the install prefix's, QUICKSAND_PLUGIN_PATH's.
  EXPECT_THAT(o.err, ContainsRegex("^config error: case.json at /probes/0/type\n"
                                   "  analysis probe \"template_energy\" is provided by plugin \"template\", which is not loaded\n"
                                   "  its library libquicksand_template.so was not found on the plugin search path\n"
                                   "  searched: [^\n]*\n"
                                   "  reinstall it, or add its folder to QUICKSAND_PLUGIN_PATH or to the case's \"plugins\"\n$"));
  EXPECT_THAT(o.err, HasSubstr("  searched: " + (dir.path() / "install" / plugin_subdir).string() + ", "));
  EXPECT_THAT(o.err, HasSubstr(", " + (dir.path() / "extra").string() + "\n"));
  EXPECT_FALSE(fs::exists(dir.path() / "case_output"));
  // describe names them too.
  const auto d = run_copy(dir, "describe probe.template_energy");
  EXPECT_EQ(d.exit_code, 2);
  EXPECT_THAT(d.err, HasSubstr("  searched: " + (dir.path() / "install" / plugin_subdir).string()));
}

TEST(PluginSearch, ALibraryThatTheNamingRuleLeavesOutIsReportedInOneLine) {
  TempDir dir("search");
  copy_install(dir.path() / "install", {"template"});
  fs::create_directories(dir.path() / "extra");
  const fs::path renamed = dir.path() / "extra" / "quicksand_template.so";  // "lib" dropped
  fs::copy_file(build_root / plugin_subdir / "libquicksand_template.so", renamed);
  const auto o = run_copy(dir, "plugins", (dir.path() / "extra").string());
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_THAT(o.out, Not(HasSubstr("template_energy")));
  EXPECT_THAT(o.err, HasSubstr("[warning] " + renamed.string() +
                               " is not loaded: a plugin folder loads only files named libquicksand_<name>.so\n"));
}

TEST(PluginSearch, ACasesPluginsEntryWinsOverTheDefaultFolders) {
  TempDir dir("search");
  copy_install(dir.path() / "install", {});
  fs::create_directories(dir.path() / "mine");
  const fs::path mine = dir.path() / "mine" / "libquicksand_template.so";
  fs::copy_file(build_root / plugin_subdir / "libquicksand_template.so", mine);
  auto c = small_case();
  c["plugins"] = {"mine"};
  dir.write("case.json", c);
  const auto o = run_copy(dir, "run case.json");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const fs::path installed = dir.path() / "install" / plugin_subdir / "libquicksand_template.so";
  EXPECT_THAT(o.err, HasSubstr("[warning] plugin \"template\" at " + fs::weakly_canonical(installed).string() +
                               " is not loaded: it is shadowed by the copy loaded first, from " +
                               fs::weakly_canonical(mine).string()));
  const auto resolved = nlohmann::json::parse(read_file(dir.path() / "case_output/resolved.json"));
  for (const auto& p : resolved["provenance"]["plugins"])
    if (p["name"] == "template") {
      EXPECT_EQ(p["library"], fs::weakly_canonical(mine).string());
    }
  // So does a PATH given to `quicksand plugins`.
  const auto listed = run_copy(dir, "plugins mine");
  EXPECT_THAT(listed.out, HasSubstr(fs::weakly_canonical(mine).string()));
  EXPECT_THAT(listed.out, Not(HasSubstr(fs::weakly_canonical(installed).string())));
}

TEST(PluginSearch, WithoutPluginLibrariesNoTypeIsRegistered) {
  TempDir dir("search");
  copy_install(dir.path() / "install", {"*"});
  const auto o = run_copy(dir, "plugins");
  EXPECT_EQ(o.exit_code, 0);
  EXPECT_THAT(o.out, Not(HasSubstr("lattice")));
  EXPECT_THAT(o.out, Not(HasSubstr("libquicksand_")));
  dir.write("case.json", small_case());
  const auto run = run_copy(dir, "run case.json");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr("particle source \"lattice\" is provided by plugin \"sources_basic\""));
}

TEST(PluginSearch, QuicksandPluginPathAddsFolders) {
  TempDir dir("search");
  copy_install(dir.path() / "install", {"template"});
  dir.write("case.json", small_case());
  const auto plugins = run_copy(dir, "plugins", (build_root / plugin_subdir).string());
  EXPECT_THAT(plugins.out, HasSubstr((build_root / plugin_subdir / "libquicksand_template.so").string()));
  // The copy's own none and sources_basic come first; the build's are skipped, not duplicates.
  EXPECT_THAT(plugins.out, HasSubstr((dir.path() / "install" / plugin_subdir / "libquicksand_none.so").string()));
  EXPECT_THAT(plugins.out, Not(HasSubstr((build_root / plugin_subdir / "libquicksand_none.so").string())));
  EXPECT_THAT(plugins.err, HasSubstr("[warning] plugin \"none\" at " +
                                     (build_root / plugin_subdir / "libquicksand_none.so").string() + " is not loaded"));
  EXPECT_EQ(run_copy(dir, "run case.json", (build_root / plugin_subdir).string()).exit_code, 0);
}

TEST(PluginSearch, ACaseListsPluginsRelativeToItself) {
  TempDir dir("search");
  copy_install(dir.path() / "install", {"template"});
  auto c = small_case();
  const fs::path lib = build_root / plugin_subdir / "libquicksand_template.so";
  c["plugins"] = {fs::relative(lib, dir.path()).string()};
  dir.write("case.json", c);
  const auto o = run_copy(dir, "run case.json");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const auto resolved = nlohmann::json::parse(read_file(dir.path() / "case_output/resolved.json"));
  EXPECT_EQ(resolved["plugins"][0], lib.lexically_normal().string());  // absolute in resolved.json
}

TEST(PluginSearch, PluginsCommandShowsFamilyPluginVersionLibraryAndSummary) {
  TempDir dir("search");
  const auto o = run_shell("env -u QUICKSAND_PLUGIN_PATH " + cli() + " plugins", dir.path());
  EXPECT_EQ(o.exit_code, 0);
  EXPECT_THAT(o.out, ContainsRegex("source +lattice +sources_basic +0\\.1\\.0 +equal spheres on a simple cubic lattice"));
  EXPECT_THAT(o.out, HasSubstr((build_root / plugin_subdir / "libquicksand_sources_basic.so").string()));
  EXPECT_THAT(o.out, ContainsRegex("probe +template_energy +template "));
  EXPECT_THAT(o.out, ContainsRegex("contact +hertz_mindlin +contact_hertz_mindlin "));
  for (const char* family : {"contact", "drag", "fluid", "coupling"})
    EXPECT_THAT(o.out, ContainsRegex(std::string(family) + " +none +none "));
}

}  // namespace
}  // namespace quicksand::test

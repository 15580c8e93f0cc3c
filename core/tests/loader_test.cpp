// The plugin loader and the registry: real shared libraries, good and deliberately broken.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "quicksand/abi.hpp"
#include "quicksand/errors.hpp"
#include "quicksand/framework.hpp"
#include "test_probe.hpp"

namespace quicksand {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;

const fs::path plugin_dir = QUICKSAND_TEST_PLUGIN_DIR;
fs::path library(const std::string& name) { return plugin_dir / ("libquicksand_" + name + ".so"); }

// The warnings logged while it lives (it replaces the default logger, then puts it back).
class CapturedWarnings {
 public:
  CapturedWarnings() : previous_(spdlog::default_logger()) {
    auto logger = std::make_shared<spdlog::logger>("captured", std::make_shared<spdlog::sinks::ostream_sink_st>(text_));
    logger->set_pattern("%l: %v");
    spdlog::set_default_logger(logger);
  }
  ~CapturedWarnings() { spdlog::set_default_logger(previous_); }
  std::string text() const { return text_.str(); }

 private:
  std::shared_ptr<spdlog::logger> previous_;
  std::ostringstream text_;
};

// A fresh folder under the temporary directory, removed by the destructor.
struct ScratchFolder {
  fs::path path;
  explicit ScratchFolder(const std::string& name) : path(fs::temp_directory_path() / name) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~ScratchFolder() { fs::remove_all(path); }
};

std::string load_error(Framework& fw, const fs::path& path) {
  try {
    fw.load_plugins(path);
  } catch (const PluginError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(PluginLoader, LoadsAPluginAndRegistersItsTypes) {
  Framework fw;
  fw.load_plugins(library("test_good"));
  ASSERT_EQ(fw.plugins().size(), 1u);
  EXPECT_EQ(fw.plugins()[0]->name, "test_good");
  EXPECT_EQ(fw.plugins()[0]->version, "1.2.3");
  EXPECT_EQ(fw.plugins()[0]->library_path, fs::canonical(library("test_good")).string());
  const RegisteredType* t = fw.registry().find(Family::analysis_probe, "test_probe");
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->plugin->name, "test_good");
  EXPECT_EQ(t->schema["properties"]["scale"]["default"], 1.0);
  EXPECT_EQ(t->citations, std::vector<std::string>{"Nobody (2026)"});
}

TEST(PluginLoader, RefusesAWrongAbiVersionNamingTheFileAndTheFix) {
  Framework fw;
  const auto msg = load_error(fw, library("test_wrong_abi"));
  EXPECT_THAT(msg, AllOf(HasSubstr(library("test_wrong_abi").string()),
                         HasSubstr("plugin ABI version " + std::to_string(QUICKSAND_ABI_VERSION + 1)),
                         HasSubstr("this quicksand has ABI version " + std::to_string(QUICKSAND_ABI_VERSION)),
                         HasSubstr("rebuild the plugin")));
  EXPECT_TRUE(fw.plugins().empty());
}

TEST(PluginLoader, RefusesAWrongBuildTagShowingBothTags) {
  Framework fw;
  const auto msg = load_error(fw, library("test_wrong_tag"));
  EXPECT_THAT(msg, AllOf(HasSubstr(library("test_wrong_tag").string()), HasSubstr("gcc-99.0;libstdc++-99"),
                         HasSubstr(QUICKSAND_BUILD_TAG), HasSubstr("rebuild the plugin")));
  EXPECT_TRUE(fw.plugins().empty());
}

TEST(PluginLoader, RefusesADuplicateNameNamingBothPluginsAndAddsNothing) {
  Framework fw;
  fw.load_plugins(library("test_good"));
  const auto msg = load_error(fw, library("test_duplicate"));
  EXPECT_THAT(msg, AllOf(HasSubstr("analysis probe \"test_probe\" is registered twice"),
                         HasSubstr("plugin \"test_good\""), HasSubstr(library("test_good").string()),
                         HasSubstr("plugin \"test_duplicate\""), HasSubstr(library("test_duplicate").string())));
  // All or nothing: the type registered before the clash did not reach the registry.
  EXPECT_EQ(fw.registry().find(Family::contact_model, "test_unique"), nullptr);
  EXPECT_EQ(fw.plugins().size(), 1u);
}

TEST(PluginLoader, RefusesAMissingLibrary) {
  Framework fw;
  const auto msg = load_error(fw, plugin_dir / "libquicksand_nowhere.so");
  EXPECT_THAT(msg, AllOf(HasSubstr((plugin_dir / "libquicksand_nowhere.so").string()), HasSubstr("does not exist")));
  const fs::path cwd = fs::current_path();
  EXPECT_THAT(load_error(fw, "nowhere.so"), HasSubstr("looked for " + (cwd / "nowhere.so").string()));
}

TEST(PluginLoader, ReportsEachLibraryInAPluginFolderThatTheNamingRuleLeavesOut) {
  const ScratchFolder folder("quicksand_loader_test_names");
  for (const char* name : {"quicksand_test_good.so", "libquicksand_test_good.so.1", "libother.so"})
    fs::copy_file(library("test_good"), folder.path / name);
  std::ofstream(folder.path / "README.txt") << "not a library";
  Framework fw;
  const CapturedWarnings warnings;
  fw.load_plugins(folder.path);
  EXPECT_TRUE(fw.plugins().empty());
  const std::string rule = " is not loaded: a plugin folder loads only files named libquicksand_<name>.so\n";
  for (const char* name : {"quicksand_test_good.so", "libquicksand_test_good.so.1", "libother.so"})
    EXPECT_THAT(warnings.text(), HasSubstr("warning: " + (folder.path / name).string() + rule)) << name;
  EXPECT_THAT(warnings.text(), Not(HasSubstr("README.txt")));
  const std::string text = warnings.text();
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 3) << "one line each";
}

TEST(PluginLoader, RefusesALibraryWithoutDescriptor) {
  Framework fw;
  const auto msg = load_error(fw, library("not_a_plugin"));
  EXPECT_THAT(msg, AllOf(HasSubstr(library("not_a_plugin").string()), HasSubstr("is not a Quicksand plugin"),
                         HasSubstr("QUICKSAND_EXPORT_PLUGIN")));
}

TEST(PluginLoader, LoadsTheSameLibraryOnceHoweverOftenItIsFound) {
  Framework fw;
  const fs::path link = fs::temp_directory_path() / "quicksand_loader_test_link.so";
  fs::remove(link);
  fs::create_symlink(library("test_good"), link);
  fw.load_plugins(library("test_good"));
  fw.load_plugins(link);                    // same file through a link
  fw.load_plugins(library("test_good"));    // same path again
  fs::remove(link);
  EXPECT_EQ(fw.plugins().size(), 1u);
  EXPECT_EQ(fw.registry().types(Family::analysis_probe).size(), 1u);
}

TEST(PluginLoader, LoadsAPluginNameOnceWhenASecondCopyIsFound) {
  const fs::path copy_dir = fs::temp_directory_path() / "quicksand_loader_test_copy";
  fs::remove_all(copy_dir);
  fs::create_directories(copy_dir);
  fs::copy_file(library("test_good"), copy_dir / "libquicksand_test_good.so");
  Framework fw;
  const CapturedWarnings warnings;
  fw.load_plugins(library("test_good"));
  fw.load_plugins(copy_dir);  // an older install, say: the first one found wins
  fs::remove_all(copy_dir);
  ASSERT_EQ(fw.plugins().size(), 1u);
  EXPECT_EQ(fw.plugins()[0]->library_path, fs::canonical(library("test_good")).string());
  // The skipped copy is always named, with the one that won.
  EXPECT_THAT(warnings.text(),
              HasSubstr("warning: plugin \"test_good\" at " + (copy_dir / "libquicksand_test_good.so").string() +
                        " is not loaded: it is shadowed by the copy loaded first, from " +
                        fs::canonical(library("test_good")).string()));
}

TEST(Framework, TwoInstancesHaveIndependentRegistries) {
  Framework a, b;
  a.load_plugins(library("test_good"));
  EXPECT_NE(a.registry().find(Family::analysis_probe, "test_probe"), nullptr);
  EXPECT_EQ(b.registry().find(Family::analysis_probe, "test_probe"), nullptr);
  // b may load the clashing plugin that a could not take alongside test_good.
  b.load_plugins(library("test_duplicate"));
  EXPECT_EQ(b.registry().find(Family::analysis_probe, "test_probe")->plugin->name, "test_duplicate");
  EXPECT_EQ(a.registry().find(Family::analysis_probe, "test_probe")->plugin->name, "test_good");
  EXPECT_EQ(a.registry().find(Family::contact_model, "test_unique"), nullptr);
}

TEST(Framework, AModelKeepsItsLibraryLoadedAfterTheFrameworkIsGone) {
  std::shared_ptr<AnalysisProbe> probe;
  {
    Framework fw;
    fw.load_plugins(library("test_good"));
    Parameters params(nlohmann::json{{"scale", 2.5}});
    probe = fw.registry().create<AnalysisProbe>("test_probe", params);
  }
  SimulationState state;
  probe->sample(state);  // virtual call into the plugin's code
  probe->sample(state);
  auto* concrete = static_cast<test::TestProbe*>(probe.get());
  EXPECT_EQ(concrete->samples(), 2);
  EXPECT_EQ(concrete->scale(), 2.5);
}

TEST(Registry, CreateRefusesAnUnknownName) {
  Framework fw;
  Parameters params(nlohmann::json::object());
  EXPECT_THROW(fw.registry().create<AnalysisProbe>("nothing", params), std::out_of_range);
}

}  // namespace
}  // namespace quicksand

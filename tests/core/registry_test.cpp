// The registry: the built plugins load, and every kind of plugin fault is refused
// with a message that names the file and the reason.
#include <sys/stat.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "util/errors.h"
#include "irl/hash.h"
#include "registry/plugin_code.h"
#include "registry/registry.h"
#include "test_support.h"

namespace irl {
namespace {

namespace fs = std::filesystem;

std::string load_error(const std::vector<fs::path>& dirs) {
  try {
    Registry::load(dirs);
  } catch (const PluginError& e) {
    return e.what();
  }
  return "";
}

// Every folder of plugins/ (but lib/, the libraries plugins share) is one plugin of
// the folder's name, and the build made each of them: read from the source tree, so that
// adding a plugin is its folder and nothing here.
TEST(Registry, FindsOnePluginPerFolderOfPlugins) {
  const Registry& r = test::built_plugins();
  std::set<std::string> folders;
  for (const auto& d : fs::directory_iterator(test::source_path("plugins")))
    if (d.is_directory() && d.path().filename() != "lib" && fs::exists(d.path() / "CMakeLists.txt"))
      folders.insert(d.path().filename().string());
  ASSERT_GE(folders.size(), 6u) << "one plugin of each kind at least";
  std::set<std::string> loaded;
  for (Kind kind : {Kind::environment, Kind::learner, Kind::trainer, Kind::recognizer,
                    Kind::integration, Kind::affordance}) {
    const auto names = r.names(kind);
    EXPECT_FALSE(names.empty()) << "no " << kind_name(kind) << " plugin was built";
    EXPECT_TRUE(std::is_sorted(names.begin(), names.end())) << kind_name(kind);
    for (const auto& n : names) {
      EXPECT_TRUE(loaded.insert(n).second) << "two plugins named " << n;
      EXPECT_EQ(r.find(kind, n)->descriptor->api_version, kApiVersion) << n;
      EXPECT_EQ(r.find(kind, n)->file.filename(), "irl_" + n + ".so");
    }
  }
  EXPECT_EQ(loaded, folders);
}

TEST(Registry, UnknownNameSuggestsAndListsTheSearchPath) {
  const std::string m = test::built_plugins().unknown_message(Kind::learner, "qlearning");
  EXPECT_NE(m.find("no learner named 'qlearning'; known: " + test::known(Kind::learner) +
                   " (did you mean 'q_learning'?); searched: "),
            std::string::npos)
      << m;
}

TEST(Registry, ALibraryWithoutTheEntryPointIsNoPlugin) {
  const std::string m = load_error({fs::path(IRL_FAULTY_PLUGIN_DIR) / "no_symbol"});
  EXPECT_NE(m.find("irl_fault_no_symbol.so: not an irl plugin: the library exports no symbol "
                   "'irl_plugin'"),
            std::string::npos)
      << m;
}

TEST(Registry, AFileThatIsNoLibraryIsRefused) {
  const fs::path dir = test::temp_dir("garbage");
  test::write_file(dir / "irl_garbage.so", "this is not an ELF file\n");
  const std::string m = load_error({dir});
  EXPECT_NE(m.find("irl_garbage.so: cannot load as a plugin library"), std::string::npos) << m;
}

TEST(Registry, APluginBuiltForAnotherApiIsRefused) {
  const std::string m = load_error({fs::path(IRL_FAULTY_PLUGIN_DIR) / "wrong_api"});
  EXPECT_NE(m.find(fmt::format("irl_fault_wrong_api.so: built for API {}, host speaks API {}",
                               kApiVersion + 1, kApiVersion)),
            std::string::npos)
      << m;
}

// Both fault plugins abort if their descriptor function is called: the stamp must
// be refused before.
TEST(Registry, APluginBuiltAgainstAnotherDescriptorLayoutIsRefusedUncalled) {
  const std::string m = load_error({fs::path(IRL_FAULTY_PLUGIN_DIR) / "wrong_layout"});
  EXPECT_NE(m.find(fmt::format("irl_fault_wrong_layout.so: built against another plugin ABI: "
                               "Descriptor of {} bytes aligned to {}, {}; the host ",
                               sizeof(Descriptor) + sizeof(void*), alignof(Descriptor),
                               kAbiStamp.abi_tag)),
            std::string::npos)
      << m;
  EXPECT_NE(m.find(fmt::format("libirl_core.so has {} bytes aligned to {}", sizeof(Descriptor),
                               alignof(Descriptor))),
            std::string::npos)
      << m;
}

TEST(Registry, APluginBuiltWithAnotherCxxLibraryAbiIsRefusedUncalled) {
  const std::string m = load_error({fs::path(IRL_FAULTY_PLUGIN_DIR) / "wrong_abi"});
  EXPECT_NE(m.find("irl_fault_wrong_abi.so: built against another plugin ABI: "),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("libstdc++ cxx11-abi 0; the host "), std::string::npos) << m;
  EXPECT_NE(m.find("libirl_core.so has "), std::string::npos) << m;
  EXPECT_NE(m.find("libstdc++ cxx11-abi 1. Rebuild"), std::string::npos) << m;
}

TEST(Registry, TheHostsStampDescribesItsDescriptor) {
  EXPECT_EQ(kAbiStamp.descriptor_size, sizeof(Descriptor));
  EXPECT_EQ(kAbiStamp.descriptor_align, alignof(Descriptor));
  EXPECT_EQ(kAbiStamp.api_version, kApiVersion);
  EXPECT_NE(std::string(kAbiStamp.abi_tag).find("itanium abi"), std::string::npos);
}

TEST(Registry, APluginFileNotNamedAfterItsPluginIsRefused) {
  const std::string m = load_error({fs::path(IRL_FAULTY_PLUGIN_DIR) / "duplicate"});
  EXPECT_NE(m.find("irl_fault_duplicate_a.so: declares the learner 'sarsa', but a plugin's file "
                   "is named irl_<its name>.so (here irl_sarsa.so)"),
            std::string::npos)
      << m;
}

TEST(Registry, TwoPluginsWithOneNameAreAClash) {
  const fs::path dir = test::temp_dir("second-sarsa");
  fs::copy_file(fs::path(IRL_BUILD_PLUGIN_DIR) / "irl_sarsa.so", dir / "irl_sarsa.so");
  const auto registry = Registry::open({dir, fs::path(IRL_BUILD_PLUGIN_DIR)});
  try {
    registry.find(Kind::learner, "sarsa");
    ADD_FAILURE() << "no clash reported";
  } catch (const PluginError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("two plugins named 'sarsa': " + (dir / "irl_sarsa.so").string() + " and "),
              std::string::npos)
        << m;
  }
  EXPECT_NE(load_error({dir, fs::path(IRL_BUILD_PLUGIN_DIR)}).find("two plugins named 'sarsa'"),
            std::string::npos);
}

// A lookup loads the one file of that name: a broken plugin beside it is not loaded
// (and not run) until every plugin is asked for.
TEST(Registry, ALookupLoadsOnlyTheNamedPlugin) {
  const fs::path dir = test::temp_dir("lazy");
  test::write_file(dir / "irl_garbage.so", "this is not an ELF file\n");
  const auto registry = Registry::open({dir, fs::path(IRL_BUILD_PLUGIN_DIR)});
  const PluginEntry* sarsa = registry.find(Kind::learner, "sarsa");
  ASSERT_NE(sarsa, nullptr);
  EXPECT_EQ(sarsa->file.filename(), "irl_sarsa.so");
  EXPECT_EQ(registry.find(Kind::environment, "sarsa"), nullptr);  // a learner, not that kind
  EXPECT_EQ(registry.find(Kind::learner, "nothing"), nullptr);
  EXPECT_THROW(registry.names(Kind::learner), PluginError);
}

TEST(Registry, OtherFilesInThePluginDirectoryAreIgnored) {
  const fs::path dir = test::temp_dir("others");
  test::write_file(dir / "README.txt", "not a plugin\n");
  test::write_file(dir / "libsomething.so", "not ours\n");
  EXPECT_TRUE(Registry::load({dir}).entries().empty());
}

TEST(Registry, SearchPathPutsTheCommandLineFirst) {
  const auto dirs = plugin_search_path("/tmp/a:/tmp/b");
  ASSERT_GE(dirs.size(), 3u);
  EXPECT_EQ(dirs[0], fs::path("/tmp/a"));
  EXPECT_EQ(dirs[1], fs::path("/tmp/b"));
}

}  // namespace
}  // namespace irl

namespace irl {
namespace {

// The owner rule without root: the check on what stat() would report, for a user 1000.
TEST(Registry, APluginOwnedByAnotherUserIsRefusedWhateverTheCallersRights) {
  const unsigned dir = S_IFDIR | 0755, file = S_IFREG | 0644;
  EXPECT_EQ(untrusted_because("/p", "directory is", dir, 1000, 1000), "") << "the user's own";
  EXPECT_EQ(untrusted_because("/p", "directory is", dir, 0, 1000), "") << "root's";
  EXPECT_EQ(untrusted_because("/p/irl_x.so", "file is", file, 1000, 1000), "");
  EXPECT_EQ(untrusted_because("/p", "directory is", dir, 65534, 1000),
            "/p: plugin directory is owned by user id 65534, not by you (1000) or root (mode "
            "0755): refused. Fix: chown it, or use a plugin directory of your own");
  EXPECT_EQ(untrusted_because("/p/irl_x.so", "file is", file, 1001, 1000).find(
                "/p/irl_x.so: plugin file is owned by user id 1001, not by you (1000)"),
            0u);
  // Writable by others is refused even when the owner is right; by group too.
  EXPECT_NE(untrusted_because("/p", "directory is", S_IFDIR | 0777, 1000, 1000)
                .find("writable by all users (mode 0777)"),
            std::string::npos);
  EXPECT_NE(untrusted_because("/p", "directory is", S_IFDIR | 0775, 0, 1000)
                .find("writable by its group (mode 0775)"),
            std::string::npos);
}

// The code hash of a plugin: its file's, and for a plugin that needs one of the
// project's shared libraries (the speech plugins, libirl_speech.so) that library's too,
// so that the prediction cache forgets what a rebuilt library decoded.
TEST(PluginCode, HashesThePluginAndTheProjectLibrariesItNeeds) {
  const Registry& r = test::built_plugins();
  const PluginEntry* table = r.find(Kind::environment, "cleaning_table");
  ASSERT_NE(table, nullptr);
  EXPECT_EQ(plugin_code_hash(*table), file_hash(table->file));
  const PluginEntry* docks = r.find(Kind::recognizer, "speech_docks");
  ASSERT_NE(docks, nullptr);
  const std::string h = plugin_code_hash(*docks);
  const auto plus = h.find('+');
  ASSERT_NE(plus, std::string::npos) << h;
  EXPECT_EQ(h.substr(0, plus), file_hash(docks->file));
  const auto lib = docks->file.parent_path().parent_path().parent_path() / "libirl_speech.so";
  ASSERT_TRUE(std::filesystem::exists(lib)) << lib;
  EXPECT_EQ(h.substr(plus + 1), file_hash(lib));
}

}  // namespace
}  // namespace irl

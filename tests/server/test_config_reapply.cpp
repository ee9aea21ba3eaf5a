// What minderd re-applies on a config change: each part exactly when a section it reads changed.
#include "support/section_patches.hpp"

#include <minder/server/config/config_schema.hpp>
#include <minder/server/config/config_store.hpp>
#include <minder/server/config_reapply.hpp>

#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace {

namespace ms = minder::server;
using nlohmann::json;

// Every applier by name.
using A = ms::ConfigAppliers;
const std::map<std::string, A::Apply A::*> kAppliers = {
    {"log_level", &A::log_level}, {"access", &A::access},   {"policy", &A::policy},       {"frames", &A::frames},
    {"devices", &A::devices},     {"control", &A::control}, {"people", &A::people},       {"source", &A::source},
    {"scene", &A::scene},         {"mqtt", &A::mqtt},       {"strangers", &A::strangers}, {"pipeline", &A::pipeline}};

// Appliers that note their names, and the config each was given.
struct Calls {
  std::set<std::string> names;
  std::shared_ptr<const ms::Config> given;

  ms::ConfigAppliers appliers() {
    ms::ConfigAppliers a;
    for (const auto& [name, member] : kAppliers)
      a.*member = [this, name = name](const std::shared_ptr<const ms::Config>& c) {
        EXPECT_TRUE(names.insert(name).second) << name << " applied twice";
        given = c;
      };
    return a;
  }
};

// The appliers a change of each of the schema's sections must call, and no others.
const std::map<std::string, std::set<std::string>> kApplied = {
    {"api", {"access", "policy"}},
    {"attention", {"scene", "pipeline"}},
    {"control", {"control", "people"}},
    {"data_dir", {}},  // read at start only
    {"detector", {"pipeline"}},
    {"devices", {"devices"}},
    {"log_level", {"log_level"}},
    {"mqtt", {"mqtt"}},
    {"people", {"people"}},
    {"recognition", {"strangers", "pipeline"}},
    {"sim", {}},  // read at start only
    {"source", {"source"}},
    {"stream", {"policy", "frames"}},
    {"tracker", {"pipeline"}},
};

// The appliers one patch calls, through a ConfigStore's listener.
Calls applied(const json& patch) {
  ms::ConfigStore store({}, {}, std::nullopt);
  Calls calls;
  store.on_change([&calls, appliers = calls.appliers()](const ms::ConfigChange& change) { ms::reapply(change, appliers); });
  (void)store.patch(patch);
  if (calls.given) {
    EXPECT_EQ(calls.given, store.typed()) << "an applier gets the new typed config";
  }
  return calls;
}

TEST(ConfigReapply, EachSectionsChangeReappliesExactlyThePartsThatReadIt) {
  for (const auto& [key, schema] : ms::config_schema()["properties"].items()) {
    SCOPED_TRACE(key);
    const auto patch = minder::test::section_patch(key);
    ASSERT_TRUE(patch) << "no patch for the schema's section " << key << " (tests/support/section_patches.hpp)";
    const auto expected = kApplied.find(key);
    ASSERT_NE(expected, kApplied.end()) << "which parts re-apply the section " << key << "?";
    for (const auto& name : expected->second) EXPECT_TRUE(kAppliers.count(name)) << name;
    EXPECT_EQ(applied(*patch).names, expected->second);
  }
}

// The keys under `schema` (dotted, from `path`) not marked x-restart, by themselves or a parent.
void keys_not_marked_restart(const json& schema, const std::string& path, std::vector<std::string>& out) {
  if (schema.value("x-restart", false)) return;
  if (!schema.contains("properties")) {
    out.push_back(path);
    return;
  }
  for (const auto& [key, child] : schema["properties"].items()) keys_not_marked_restart(child, path + "." + key, out);
}

// A section no part re-applies takes effect at the next start only, so the API must say so: its
// every key is marked x-restart, and a PATCH of it reports what it changed as restart_required.
TEST(ConfigReapply, ASectionNothingReappliesNeedsARestartForEveryKey) {
  for (const auto& [key, parts] : kApplied) {
    if (!parts.empty()) continue;
    SCOPED_TRACE(key);
    std::vector<std::string> unmarked;
    keys_not_marked_restart(ms::config_schema()["properties"][key], key, unmarked);
    EXPECT_EQ(unmarked, std::vector<std::string>{}) << "read at start only, but not marked x-restart";
    ms::ConfigStore store({}, {}, std::nullopt);
    const auto result = store.patch(*minder::test::section_patch(key));
    ASSERT_FALSE(result.changed.empty());
    EXPECT_EQ(result.restart_required, result.changed);
  }
}

TEST(ConfigReapply, NewDevicesRestartTheControlLoopWithThemSoControlIsNotAppliedTwice) {
  const Calls calls = applied({{"devices", minder::test::section_patches().at("devices")},
                               {"control", minder::test::section_patches().at("control")}});
  EXPECT_EQ(calls.names, (std::set<std::string>{"devices", "people"}));
}

TEST(ConfigReapply, AChangeOfNoReadValueAppliesNothing) {
  // mqtt.prefix with no broker (mqtt.url null): the document changes, the typed value does not.
  EXPECT_TRUE(applied({{"mqtt", {{"prefix", "others"}}}}).names.empty());
}

TEST(ConfigReapply, AMissingApplierIsSkipped) {
  ms::ConfigStore store({}, {}, std::nullopt);
  std::set<std::string> names;
  ms::ConfigAppliers only_frames;
  only_frames.frames = [&names](const auto&) { names.insert("frames"); };
  store.on_change([&](const ms::ConfigChange& change) { ms::reapply(change, only_frames); });
  (void)store.patch(*minder::test::section_patch("stream"));
  EXPECT_EQ(names, std::set<std::string>{"frames"});
}

}  // namespace

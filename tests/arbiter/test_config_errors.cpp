// Configuration errors name the file, the line and the key, and say what is wrong; the
// shipped case-bases load into the configuration of the paper's test 2.

#include <gtest/gtest.h>

#include <string>

#include "arbiter_fixtures.hpp"
#include "tacit/arbiter/arbiter.hpp"
#include "tacit/arbiter/controller.hpp"

namespace tacit::arbiter {
namespace {

using test::fill;
using test::line_of;
using test::TempDir;
using test::WorldBuilder;

::testing::AssertionResult mentions(const ConfigError& e, const std::string& text) {
  if (std::string(e.what()).find(text) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "the error does not say \"" << text << "\": " << e.what();
}

// A valid configuration; each test breaks one thing in it.
const std::string kGood =
    "controller: arbiter\n"
    "behaviors:\n"
    "  get_ball: {name: get_object, casebase: {get}, bind: {object: ball}}\n"
    "  sideline:\n"
    "    name: go_sideline\n"
    "    casebase: {sideline}\n"
    "layers:\n"
    "  - parallel:\n"
    "      - {behavior: get_ball, when: \"not has_ball\"}\n"
    "      - {behavior: sideline, when: has_ball, weight: 2}\n"
    "  - sequence:\n"
    "      - {behavior: get_ball, until: has_ball}\n"
    "      - {behavior: sideline}\n"
    "  - override: {behavior: get_ball, when: \"obstacle_ahead(0.5)\"}\n";

class ConfigErrorTest : public ::testing::Test {
 protected:
  ConfigErrorTest()
      : get_(dir_.case_base("get.csv", cbr::Behavior::kGetObject, {1, 0, 0, 0})),
        sideline_(dir_.case_base("sideline.csv", cbr::Behavior::kGoSideline, {0, 1, 0, 0})) {}

  std::string with_paths(const std::string& text) const {
    return fill(fill(text, "get", get_), "sideline", sideline_);
  }

  // Writes `text` (with the case-base paths filled in) to a file and loads it.
  std::unique_ptr<Controller> load(const std::string& text) {
    path_ = dir_.write("agent.yaml", with_paths(text));
    return make_controller(ConfigNode::load_file(path_));
  }

  // The good configuration with `from` replaced by `to`.
  static std::string good_with(const std::string& from, const std::string& to) {
    const auto at = kGood.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    std::string text = kGood;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
  }

  // Replaces `from` by `to` in the good configuration, loads it and returns the error.
  ConfigError error_for(const std::string& from, const std::string& to) {
    const std::string text = good_with(from, to);
    broken_ = with_paths(text);
    try {
      load(text);
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.file(), path_);
      return e;
    }
    ADD_FAILURE() << "loaded:\n" << broken_;
    return ConfigError("", 0, "", "");
  }
  int line(const std::string& needle) const { return line_of(broken_, needle); }
  // error_for, and the error names `key` and the line that holds `at`.
  ConfigError error_at(const std::string& from, const std::string& to, const std::string& key,
                       const std::string& at) {
    SCOPED_TRACE("'" + from + "' -> '" + to + "'");
    ConfigError e = error_for(from, to);
    EXPECT_EQ(e.key(), key);
    EXPECT_EQ(e.line(), line(at));
    return e;
  }

  TempDir dir_;
  std::string get_;
  std::string sideline_;
  std::string path_;
  std::string broken_;
};

TEST_F(ConfigErrorTest, TheGoodConfigurationLoads) {
  const auto c = load(kGood);
  EXPECT_STREQ(c->name(), "arbiter");
  EXPECT_EQ(dynamic_cast<const Arbiter&>(*c).layer_count(), 3u);
}

TEST_F(ConfigErrorTest, UnknownBehaviourInALayer) {
  const auto e = error_at("{behavior: sideline, when", "{behavior: sidelien, when",
                          "layers[0].parallel[1].behavior", "sidelien");
  EXPECT_TRUE(
      mentions(e, "unknown behaviour 'sidelien' (defined under behaviors: get_ball, sideline)"));
}

TEST_F(ConfigErrorTest, UnknownLearntBehaviourName) {
  const auto e = error_at("name: go_sideline", "name: go_sidelines", "behaviors.sideline.name",
                          "go_sidelines");
  EXPECT_TRUE(mentions(e, "unknown behaviour 'go_sidelines'"));
}

TEST_F(ConfigErrorTest, BadConditionSyntax) {
  const auto e = error_at("when: \"not has_ball\"", "when: \"not has_ball and\"",
                          "layers[0].parallel[0].when", "not has_ball and");
  EXPECT_TRUE(mentions(e,
                       "bad condition \"not has_ball and\": column 17: the "
                       "condition ends where a condition was expected"));
}

TEST_F(ConfigErrorTest, UnknownConditionAtom) {
  const auto e = error_at("until: has_ball", "until: has_the_ball", "layers[1].sequence[0].until",
                          "has_the_ball");
  EXPECT_TRUE(mentions(e, "unknown condition 'has_the_ball'"));
}

TEST_F(ConfigErrorTest, DistancesAreMetres) {
  const auto e = error_at("obstacle_ahead(0.5)", "obstacle_ahead(50)", "layers[2].override.when",
                          "obstacle_ahead(50)");
  EXPECT_TRUE(mentions(e, "must be in (0, 5] metres"));
}

TEST_F(ConfigErrorTest, MissingCaseBase) {
  const auto missing_key = error_at("    casebase: {sideline}\n", "", "behaviors.sideline.casebase",
                                    "    name: go_sideline");  // the behaviour's map
  EXPECT_TRUE(mentions(missing_key, "missing"));

  const auto no_file = error_at("casebase: {sideline}", "casebase: /nonexistent/sideline.csv",
                                "behaviors.sideline.casebase", "/nonexistent/sideline.csv");
  EXPECT_TRUE(mentions(no_file, "/nonexistent/sideline.csv"));

  const auto wrong_kind = error_for("casebase: {sideline}", "casebase: {get}");
  EXPECT_EQ(wrong_kind.key(), "behaviors.sideline.casebase");
  EXPECT_TRUE(mentions(wrong_kind, "is a case-base for get_object, not go_sideline"));
}

TEST_F(ConfigErrorTest, StructuralMistakes) {
  error_at("  - sequence:", "  - sequense:", "layers[1].sequense", "sequense");

  auto e = error_for("      - {behavior: get_ball, until: has_ball}\n",
                     "      - {behavior: get_ball}\n");
  EXPECT_EQ(e.key(), "layers[1].sequence[0].until");
  EXPECT_TRUE(mentions(e, "the steps after this one never run"));

  e = error_for("      - {behavior: get_ball, until: has_ball}\n",
                "      - {behavior: get_ball, until: has_ball, back_when: \"not has_ball\"}\n");
  EXPECT_EQ(e.key(), "layers[1].sequence[0].back_when");
  EXPECT_TRUE(mentions(e, "no step before it"));

  e = error_for("      - {behavior: sideline}\n",
                "      - {behavior: sideline, back_when: has_bal}\n");
  EXPECT_EQ(e.key(), "layers[1].sequence[1].back_when");

  error_at("weight: 2", "weight: 0", "layers[0].parallel[1].weight", "weight: 0");
  error_at("when: has_ball, weight", "wen: has_ball, weight", "layers[0].parallel[1].wen", "wen:");

  e = error_for("bind: {object: ball}", "bind: {object: ballz}");
  EXPECT_EQ(e.key(), "behaviors.get_ball.bind.object");
  EXPECT_TRUE(mentions(e, "unknown object 'ballz'"));

  e = error_for("controller: arbiter", "controller: arbitre");
  EXPECT_EQ(e.key(), "controller");
  EXPECT_EQ(e.line(), 1);
  EXPECT_TRUE(mentions(e, "(expected arbiter, learnt_behavior,"));
}

TEST_F(ConfigErrorTest, TheBallContestIsOneTopLevelSetting) {
  // contesting_ball without the radius would never hold: it is rejected where it is used.
  const std::string contested = "when: \"obstacle_ahead(0.5) and not contesting_ball\"";
  auto e = error_at("when: \"obstacle_ahead(0.5)\"", contested, "layers[2].override.when",
                    "contesting_ball");
  EXPECT_TRUE(mentions(e, "needs contest_ball_m"));

  // With it, the same condition loads.
  EXPECT_NO_THROW(
      load(good_with("when: \"obstacle_ahead(0.5)\"", contested) + "contest_ball_m: 0.3\n"));

  // The radius is metres, and avoid collision no longer has a key of its own for it.
  error_at("layers:", "contest_ball_m: 30\nlayers:", "contest_ball_m", "contest_ball_m: 30");
  e = error_at("layers:", "avoid_collision: {enabled: true, contest_ball_m: 0.3}\nlayers:",
               "avoid_collision.contest_ball_m", "avoid_collision");
  EXPECT_TRUE(mentions(e, "moved to the top level"));
}

// The paper's test 2 attacker (sec. IV) over the shipped case-bases: the right behaviours
// are active in each situation.
TEST(ArbiterShippedCaseBases, PaperTest2AttackerSelectsItsBehaviours) {
  const auto c = make_controller(ConfigNode::from_string(
      "controller: arbiter\n"
      "behaviors:\n"
      "  avoid:    {name: avoid_object, casebase: casebases/avoid_object.csv,"
      " bind: {object: nearest_robot}}\n"
      "  parallel: {name: move_in_parallel, casebase: casebases/move_in_parallel.csv,"
      " bind: {object: nearest_teammate}}\n"
      "  get_ball: {name: get_object, casebase: casebases/get_object.csv, bind: {object: ball}}\n"
      "  sideline: {name: go_sideline, casebase: casebases/go_sideline.csv}\n"
      "  get_goal: {name: get_object, casebase: casebases/get_object.csv,"
      " bind: {object: enemy_goal}}\n"
      "layers:\n"
      "  - parallel:\n"
      "      - {behavior: parallel, when: \"not has_ball and not closest_to_ball\"}\n"
      "      - {behavior: get_ball, when: \"not has_ball and closest_to_ball\"}\n"
      "      - {behavior: sideline, when: \"has_ball and not goal_within(1.0)\"}\n"
      "      - {behavior: get_goal, when: \"has_ball and goal_within(1.0)\"}\n"
      "  - override: {behavior: avoid, when: \"obstacle_ahead(0.5)\"}\n",
      "test2.yaml"));
  auto active = [&](const world_model::WorldModel& w) {
    const Decision d = c->decide(w);
    std::string out;
    for (std::size_t i = 0; i < d.activation_count; ++i) {
      out += (out.empty() ? "" : " ") + std::string(d.activations[i].name) + "(" +
             std::string(d.activations[i].bound_object) + ")";
    }
    return out;
  };
  const Pose2 mate{-0.5, 0.5, 0};
  EXPECT_EQ(active(WorldBuilder({-0.5, -0.3, 0}).ball({0, -0.2}).teammate("r2", mate).build()),
            "get_object(ball)");
  EXPECT_EQ(active(WorldBuilder({-0.5, -0.3, 0}).ball({-0.4, 0.6}).teammate("r2", mate).build()),
            "move_in_parallel(nearest_teammate)");
  EXPECT_EQ(active(WorldBuilder({-0.5, -0.3, 0}).holding_ball().teammate("r2", mate).build()),
            "go_sideline(sideline)");
  EXPECT_EQ(active(WorldBuilder({0.3, -0.3, 0}).holding_ball().teammate("r2", mate).build()),
            "get_object(enemy_goal)");
}

}  // namespace
}  // namespace tacit::arbiter

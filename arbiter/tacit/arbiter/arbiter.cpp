#include "tacit/arbiter/arbiter.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace tacit::arbiter {

namespace {

constexpr double kMaxWeight = 1000.0;

// A command's translation in the field frame (Pose2's rotation, the robot's heading only).
Vec2 field_translation(const world_model::WorldModel& world, const Decision& d) {
  return Pose2{0, 0, world.self_pose().theta}.to_world({d.forward, d.strafe});
}

// The field walls (bit 0: +x, 1: -x, 2: +y, 3: -y) that the robot's centre is nearer than
// `margin` to and that the command's translation heads towards.
unsigned walls_stepped_towards(const world_model::WorldModel& world, const Decision& d,
                               double margin) {
  const Pose2& me = world.self_pose();
  const Vec2 v = field_translation(world, d);
  const double hl = world.field().half_length(), hw = world.field().half_width();
  unsigned walls = 0;
  if (v.x > 0 && me.x > hl - margin) walls |= 1u;
  if (v.x < 0 && me.x < -hl + margin) walls |= 2u;
  if (v.y > 0 && me.y > hw - margin) walls |= 4u;
  if (v.y < 0 && me.y < -hw + margin) walls |= 8u;
  return walls;
}

// `d` with the field-frame component of its translation towards each of `walls` reversed.
void reverse_towards(const world_model::WorldModel& world, unsigned walls, Decision& d) {
  Vec2 v = field_translation(world, d);
  if (((walls & 1u) && v.x > 0) || ((walls & 2u) && v.x < 0)) v.x = -v.x;
  if (((walls & 4u) && v.y > 0) || ((walls & 8u) && v.y < 0)) v.y = -v.y;
  const Vec2 local = Pose2{0, 0, world.self_pose().theta}.to_local(v);
  d.forward = std::clamp(local.x, -1.0, 1.0);
  d.strafe = std::clamp(local.y, -1.0, 1.0);
}

Condition condition_at(const ConfigNode& node, const std::string& key,
                       const ArbiterSettings& settings) {
  const auto text = node.get<std::string>(key);
  try {
    Condition c = Condition::parse(text);
    if (c.uses(ConditionAtom::kContestingBall) && !(settings.contest.radius_m > 0)) {
      node.fail(key, "contesting_ball in \"" + text +
                         "\" needs contest_ball_m (metres, at the top level of the agent "
                         "configuration)");
    }
    return c;
  } catch (const ConditionError& e) {
    node.fail(key, "bad condition \"" + text + "\": " + e.what());
  }
}

double weight_at(const ConfigNode& node) {
  const double w = node.number_or("weight", 1.0, 0.0, kMaxWeight);
  if (w <= 0) node.fail("weight", "must be greater than 0 (leave a behaviour out to disable it)");
  return w;
}

}  // namespace

ArbiterSettings ArbiterSettings::from_config(const ConfigNode& root) {
  ArbiterSettings s;
  if (auto n = root.maybe_child("avoid_collision")) s.avoid = AvoidCollisionParams::from_config(*n);
  s.contest.radius_m = root.number_or("contest_ball_m", s.contest.radius_m, 0.0, 1.0);
  return s;
}

std::unique_ptr<Arbiter> Arbiter::from_config(const ConfigNode& root) {
  const ArbiterSettings settings = ArbiterSettings::from_config(root);
  std::unique_ptr<Arbiter> a(new Arbiter("arbiter", settings));

  const ConfigNode behaviors = root.child("behaviors");
  const std::vector<std::string> names = behaviors.keys();
  if (names.empty()) root.fail("behaviors", "no behaviours defined");
  for (const std::string& name : names) {
    a->behaviors_.push_back(BoundBehavior::from_config(behaviors.child(name)));
  }
  std::string defined;
  for (const std::string& name : names) defined += (defined.empty() ? "" : ", ") + name;
  auto behavior_at = [&](const ConfigNode& node) {
    const auto key = node.get<std::string>("behavior");
    const auto it = std::find(names.begin(), names.end(), key);
    if (it == names.end()) {
      node.fail("behavior",
                "unknown behaviour '" + key + "' (defined under behaviors: " + defined + ")");
    }
    return static_cast<std::size_t>(it - names.begin());
  };

  const ConfigNode layers = root.child("layers");
  std::size_t contributors = 0;  // behaviours that can be active in the blend at once
  for (const ConfigNode& layer : layers.elements()) {
    const std::vector<std::string> kind = layer.keys();
    if (kind.size() != 1) {
      layer.fail("", "a layer is exactly one of parallel:, sequence:, override:");
    }
    Layer l;
    if (kind[0] == "parallel") {
      l.kind = LayerKind::kParallel;
      for (const ConfigNode& m : layer.child("parallel").elements()) {
        m.expect_only({"behavior", "when", "weight"});
        Entry e;
        e.behavior = behavior_at(m);
        e.when = m.has("when") ? condition_at(m, "when", settings) : Condition::always();
        e.weight = weight_at(m);
        l.entries.push_back(std::move(e));
      }
      contributors += l.entries.size();
    } else if (kind[0] == "sequence") {
      l.kind = LayerKind::kSequence;
      const std::vector<ConfigNode> steps = layer.child("sequence").elements();
      for (std::size_t i = 0; i < steps.size(); ++i) {
        const ConfigNode& s = steps[i];
        s.expect_only({"behavior", "until", "back_when", "weight"});
        Entry e;
        e.behavior = behavior_at(s);
        if (s.has("until")) {
          e.until = condition_at(s, "until", settings);
        } else if (i + 1 < steps.size()) {
          s.fail("until", "missing: without it the steps after this one never run");
        }
        if (s.has("back_when")) {
          if (i == 0) s.fail("back_when", "the first step has no step before it to go back to");
          e.back_when = condition_at(s, "back_when", settings);
        }
        e.weight = weight_at(s);
        l.entries.push_back(std::move(e));
      }
      contributors += 1;
    } else if (kind[0] == "override") {
      l.kind = LayerKind::kOverride;
      const ConfigNode o = layer.child("override");
      o.expect_only({"behavior", "when", "until", "wall_margin_m"});
      Entry e;
      e.behavior = behavior_at(o);
      e.when = condition_at(o, "when", settings);
      if (o.has("until")) e.until = condition_at(o, "until", settings);
      e.wall_margin_m = o.number_or("wall_margin_m", 0.0, 0.0, 1.0);
      l.entries.push_back(std::move(e));
    } else {
      // The key's own line (fail() would name its value's, the next line for a block list).
      throw ConfigError(layer.file(), layer.line(), layer.path() + "." + kind[0],
                        "unknown layer (expected parallel, sequence or override)");
    }
    if (l.entries.empty()) layer.fail(kind[0], "empty");
    a->layers_.push_back(std::move(l));
  }
  if (a->layers_.empty()) root.fail("layers", "no layers: the robot would never move");
  if (contributors > kMaxActivations) {
    root.fail("layers", std::to_string(contributors) +
                            " behaviours could be blended at once; the decision explains at most " +
                            std::to_string(kMaxActivations));
  }
  a->state_.resize(a->layers_.size());
  return a;
}

std::unique_ptr<Arbiter> Arbiter::single(BoundBehavior behavior, const ArbiterSettings& settings,
                                         const char* name) {
  std::unique_ptr<Arbiter> a(new Arbiter(name, settings));
  a->behaviors_.push_back(std::move(behavior));
  Layer l;
  l.kind = LayerKind::kParallel;
  l.entries.push_back(Entry{.behavior = 0, .when = Condition::always()});
  a->layers_.push_back(std::move(l));
  a->state_.resize(1);
  return a;
}

void Arbiter::reset() {
  std::fill(state_.begin(), state_.end(), LayerState{});
  previous_forward_ = 0;
  previous_strafe_ = 0;
  avoid_state_ = {};
}

void Arbiter::update_state(const ConditionContext& context) const noexcept {
  for (std::size_t i = 0; i < layers_.size(); ++i) {
    const Layer& layer = layers_[i];
    LayerState& s = state_[i];
    switch (layer.kind) {
      case LayerKind::kParallel:
        break;
      case LayerKind::kSequence:
        if (s.step < layer.entries.size() && layer.entries[s.step].back_when &&
            layer.entries[s.step].back_when->evaluate(context)) {
          --s.step;  // the first step has no back_when, so step > 0 here
          break;
        }
        while (s.step < layer.entries.size() && layer.entries[s.step].until &&
               layer.entries[s.step].until->evaluate(context)) {
          ++s.step;
        }
        break;
      case LayerKind::kOverride: {
        const Entry& e = layer.entries.front();
        if (!s.triggered) {
          s.triggered = e.when.evaluate(context);
        } else {
          s.triggered = e.until ? !e.until->evaluate(context) : e.when.evaluate(context);
        }
        break;
      }
    }
  }
}

Decision Arbiter::blend(const world_model::WorldModel& world,
                        const ConditionContext& context) const noexcept {
  Decision d;
  double total = 0;
  double action_weight = 0;
  auto add = [&](const Entry& e) {
    const BehaviorOutput out = behaviors_[e.behavior].decide(world);
    Activation a = out.decision.activations[0];
    a.weight = out.contributes ? e.weight : 0.0;
    d.explain(a);
    if (!out.contributes) return;
    total += e.weight;
    d.forward += e.weight * out.decision.forward;
    d.strafe += e.weight * out.decision.strafe;
    d.turn += e.weight * out.decision.turn;
    if (out.decision.action != Action::kNone && e.weight > action_weight) {
      d.action = out.decision.action;
      action_weight = e.weight;
    }
  };
  for (std::size_t i = 0; i < layers_.size(); ++i) {
    const Layer& layer = layers_[i];
    if (layer.kind == LayerKind::kParallel) {
      for (const Entry& e : layer.entries) {
        if (e.when.evaluate(context)) add(e);
      }
    } else if (layer.kind == LayerKind::kSequence && state_[i].step < layer.entries.size()) {
      add(layer.entries[state_[i].step]);
    }
  }
  if (total > 0) {
    d.forward /= total;
    d.strafe /= total;
    d.turn /= total;
    for (std::size_t k = 0; k < d.activation_count; ++k) d.activations[k].weight /= total;
  }
  if (d.activation_count == 0) d.explain({"idle", "", 1.0, -1, 0.0});
  return d;
}

Decision Arbiter::decide(const world_model::WorldModel& world) const noexcept {
  const ConditionContext context{world, moving_direction_rad(previous_forward_, previous_strafe_),
                                 settings_.contest};
  update_state(context);
  std::optional<Decision> chosen;
  for (std::size_t i = 0; i < layers_.size() && !chosen; ++i) {
    LayerState& s = state_[i];
    if (layers_[i].kind != LayerKind::kOverride) continue;
    if (!s.triggered) {
      s.mirrored_walls = 0;
      continue;
    }
    const Entry& e = layers_[i].entries.front();
    BehaviorOutput out = behaviors_[e.behavior].decide(world);
    if (!out.contributes) continue;
    if (e.wall_margin_m > 0) {
      s.mirrored_walls |= walls_stepped_towards(world, out.decision, e.wall_margin_m);
      if (s.mirrored_walls) reverse_towards(world, s.mirrored_walls, out.decision);
    }
    chosen = out.decision;
  }
  Decision d = chosen ? *chosen : blend(world, context);
  if (auto emergency =
          avoid_collision(world, d, settings_.avoid, settings_.contest, &avoid_state_)) {
    d = *emergency;
  }
  previous_forward_ = d.forward;
  previous_strafe_ = d.strafe;
  return d;
}

}  // namespace tacit::arbiter

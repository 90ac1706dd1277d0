#include "tacit/arbiter/bound_behavior.hpp"

#include <array>
#include <exception>
#include <stdexcept>
#include <utility>

namespace tacit::arbiter {

namespace {

// The `bind:` keys of a behaviour and the Situation slot each fills (Table I objects).
struct BindingKey {
  const char* key;
  bool slot1;  // object1 (else object2)
};

std::vector<BindingKey> binding_keys(cbr::Behavior b) {
  switch (b) {
    case cbr::Behavior::kGetObject:
    case cbr::Behavior::kAvoidObject:
      return {{"object", true}};
    case cbr::Behavior::kMoveInParallel:
      return {{"object", false}};
    case cbr::Behavior::kDefendObject:
      return {{"object1", true}, {"object2", false}};
    case cbr::Behavior::kGoSideline:
      return {};
  }
  return {};
}

}  // namespace

BoundBehavior::BoundBehavior(cbr::LearntBehavior learnt, std::optional<ObjectBinding> object1,
                             std::optional<ObjectBinding> object2)
    : learnt_(std::move(learnt)) {
  for (const BindingKey& k : binding_keys(learnt_.behavior())) {
    const std::optional<ObjectBinding>& given = k.slot1 ? object1 : object2;
    if (!given) {
      throw std::invalid_argument(std::string(cbr::behavior_name(learnt_.behavior())) +
                                  " needs its " + k.key + " bound");
    }
    (k.slot1 ? object1_ : object2_) = given;
  }
  std::string objects;
  for (const auto& slot : {object1_, object2_}) {
    if (slot) objects += (objects.empty() ? "" : ",") + std::string(binding_name(*slot));
  }
  label_ = std::string(cbr::behavior_name(learnt_.behavior())) + "(" + objects + ")";
  bound_object_ = objects.empty() ? "sideline" : objects;
}

BoundBehavior BoundBehavior::from_config(const ConfigNode& node) {
  node.expect_only({"name", "casebase", "bind"});
  const auto name = node.get<std::string>("name");
  const auto behavior = cbr::parse_behavior(name);
  if (!behavior) {
    node.fail("name",
              "unknown behaviour '" + name + "' (expected " + cbr::behavior_names_list() + ")");
  }
  std::string path = node.get<std::string>("casebase");
  if (path.empty()) node.fail("casebase", "empty path");
  if (path[0] != '/') path = shipped_path(path);
  cbr::LearntBehavior learnt = [&] {
    try {
      return cbr::LearntBehavior::load(path);
    } catch (const std::exception& e) {
      node.fail("casebase", e.what());
    }
  }();
  if (learnt.behavior() != *behavior) {
    node.fail("casebase", path + " is a case-base for " +
                              std::string(cbr::behavior_name(learnt.behavior())) + ", not " + name);
  }
  const auto keys = binding_keys(*behavior);
  if (keys.empty()) {
    if (node.has("bind")) node.fail("bind", name + " takes no objects");
    return BoundBehavior(std::move(learnt), std::nullopt, std::nullopt);
  }
  const ConfigNode bind = node.child("bind");
  for (const std::string& k : bind.keys()) {
    bool known = false;
    for (const BindingKey& b : keys) known = known || k == b.key;
    if (!known) bind.fail(k, "not an object of " + name);
  }
  std::array<std::optional<ObjectBinding>, 2> slots;
  for (const BindingKey& k : keys) {
    const auto value = bind.get<std::string>(k.key);
    const auto b = parse_binding(value);
    if (!b) {
      bind.fail(k.key, "unknown object '" + value + "' (expected " + binding_names_list() + ")");
    }
    slots[k.slot1 ? 0 : 1] = *b;
  }
  return BoundBehavior(std::move(learnt), slots[0], slots[1]);
}

BehaviorOutput BoundBehavior::decide(const world_model::WorldModel& world) const noexcept {
  cbr::Situation s;
  s.robot = world.self_pose();
  s.theta_ref_rad = sideline_reference(world);
  bool known = true;
  auto where = [&](const std::optional<ObjectBinding>& slot) -> Vec2 {
    if (!slot) return {};
    const auto p = resolve(*slot, world);
    if (!p) known = false;
    return p.value_or(Vec2{});
  };
  s.object1 = where(object1_);
  s.object2 = where(object2_);

  BehaviorOutput out;
  Decision& d = out.decision;
  const std::string_view name = cbr::behavior_name(learnt_.behavior());
  if (!known) {
    // Get object looks for what it should get, defend object for what it defends against
    // (a trainer first turns to find the ball); the others have nothing to go on.
    out.contributes = learnt_.behavior() == cbr::Behavior::kGetObject ||
                      learnt_.behavior() == cbr::Behavior::kDefendObject;
    if (out.contributes) d.turn = kSearchTurn;
    if (learnt_.behavior() == cbr::Behavior::kDefendObject && object1_) {
      // Defend object, no attacker in sight: it comes from beyond what is defended. Face away
      // from that (as the trainer stands, facing the field) and let the panning head look,
      // rather than spin: spinning, the robot both loses its pose and sweeps its view past
      // the attacker as often as onto it.
      if (const auto defended = resolve(*object1_, world)) {
        const double away = wrap_angle(polar_from(s.robot, *defended).bearing + kPi);
        d.turn = std::abs(away) < kFacingAway_rad
                     ? 0.0
                     : std::clamp(1.2 * away, -kSearchTurn, kSearchTurn);
      }
    }
    d.explain({name, bound_object_, 1.0, -1, 0.0});
    return out;
  }
  const cbr::Decision c = learnt_.decide(s);
  out.contributes = c.valid();  // a non-finite pose retrieves nothing
  d.forward = c.output.forward;
  d.strafe = c.output.strafe;
  d.turn = c.output.turn;
  d.action = static_cast<Action>(c.output.action);
  d.explain({name, bound_object_, 1.0, static_cast<int>(c.case_id), c.distance});
  return out;
}

}  // namespace tacit::arbiter

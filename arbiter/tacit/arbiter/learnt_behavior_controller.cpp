#include "tacit/arbiter/learnt_behavior_controller.hpp"

#include <algorithm>

#include "tacit/arbiter/placeholder_controller.hpp"

namespace tacit::arbiter {

namespace {
// Which binding keys each behaviour takes (Table I objects).
std::vector<std::string> binding_keys(cbr::Behavior b) {
  switch (b) {
    case cbr::Behavior::kGetObject:
    case cbr::Behavior::kAvoidObject:
    case cbr::Behavior::kMoveInParallel:
      return {"object"};
    case cbr::Behavior::kDefendObject:
      return {"object1", "object2"};
    case cbr::Behavior::kGoSideline:
      return {};
  }
  return {};
}
}  // namespace

BoundBehavior::BoundBehavior(cbr::LearntBehavior learnt,
                             std::map<std::string, ObjectBinding> bindings)
    : learnt_(std::move(learnt)), bindings_(std::move(bindings)) {
  std::string objects;
  for (const auto& [key, b] : bindings_) {
    objects += (objects.empty() ? "" : ",") + std::string(binding_name(b));
  }
  label_ = std::string(cbr::behavior_name(learnt_.behavior())) + "(" + objects + ")";
  bound_object_ = objects.empty() ? "sideline" : objects;
}

BoundBehavior BoundBehavior::from_config(const ConfigNode& node) {
  node.expect_only({"name", "casebase", "bind"});
  const auto name = node.get<std::string>("name");
  const auto behavior = cbr::parse_behavior(name);
  if (!behavior) node.fail("name", "unknown behaviour '" + name + "' (expected " +
                                       cbr::behavior_names_list() + ")");
  std::string path = node.get<std::string>("casebase");
  if (!path.empty() && path[0] != '/') path = shipped_path(path);
  cbr::LearntBehavior learnt = [&] {
    try {
      return cbr::LearntBehavior::load(path);
    } catch (const std::exception& e) {
      node.fail("casebase", e.what());
    }
  }();
  if (learnt.behavior() != *behavior) {
    node.fail("casebase", path + " is a case-base for " +
                              std::string(cbr::behavior_name(learnt.behavior())) + ", not " +
                              name);
  }
  std::map<std::string, ObjectBinding> bindings;
  const auto keys = binding_keys(*behavior);
  if (!keys.empty()) {
    const ConfigNode bind = node.child("bind");
    for (const std::string& k : bind.keys()) {
      if (std::find(keys.begin(), keys.end(), k) == keys.end()) {
        bind.fail(k, "not an object of " + name);
      }
    }
    for (const std::string& k : keys) {
      const auto value = bind.get<std::string>(k);
      const auto b = parse_binding(value);
      if (!b) bind.fail(k, "unknown object '" + value + "' (expected " + binding_names_list() + ")");
      bindings[k] = *b;
    }
  }
  return BoundBehavior(std::move(learnt), std::move(bindings));
}

Decision BoundBehavior::decide(const world_model::WorldModel& world, bool& known) const {
  cbr::Situation s;
  s.robot = world.self_pose();
  s.theta_ref_rad = sideline_reference(world);
  known = true;
  auto bound = [&](const char* key) -> Vec2 {
    const auto it = bindings_.find(key);
    if (it == bindings_.end()) return {};
    const auto where = resolve(it->second, world);
    if (!where) known = false;
    return where.value_or(Vec2{});
  };
  switch (learnt_.behavior()) {
    case cbr::Behavior::kGetObject:
    case cbr::Behavior::kAvoidObject:
      s.object1 = bound("object");
      break;
    case cbr::Behavior::kMoveInParallel:
      s.object2 = bound("object");
      break;
    case cbr::Behavior::kDefendObject:
      s.object1 = bound("object1");
      s.object2 = bound("object2");
      break;
    case cbr::Behavior::kGoSideline:
      break;
  }
  Decision d;
  if (!known) {
    d.explain({cbr::behavior_name(learnt_.behavior()), bound_object_, 0.0, -1, 0.0});
    return d;
  }
  const cbr::Decision c = learnt_.decide(s);
  d.forward = c.output.forward;
  d.strafe = c.output.strafe;
  d.turn = c.output.turn;
  d.action = static_cast<Action>(c.output.action);
  d.explain({cbr::behavior_name(learnt_.behavior()), bound_object_, 1.0,
             static_cast<int>(c.case_id), c.distance});
  return d;
}

std::unique_ptr<LearntBehaviorController> LearntBehaviorController::from_config(
    const ConfigNode& root) {
  BoundBehavior behavior = BoundBehavior::from_config(root.child("behavior"));
  AvoidCollisionParams avoid;
  if (auto n = root.maybe_child("avoid_collision")) avoid = AvoidCollisionParams::from_config(*n);
  return std::unique_ptr<LearntBehaviorController>(
      new LearntBehaviorController(std::move(behavior), avoid));
}

Decision LearntBehaviorController::decide(const world_model::WorldModel& world) const {
  bool known = true;
  Decision d = behavior_.decide(world, known);
  if (!known && behavior_.learnt().behavior() == cbr::Behavior::kGetObject) {
    d.turn = 0.6;  // the object is out of sight: look around for it
  }
  if (auto override = avoid_collision(world, d, avoid_)) return *override;
  return d;
}

std::unique_ptr<Controller> make_controller(const ConfigNode& root) {
  const auto kind = root.get<std::string>("controller");
  if (kind == "learnt_behavior") return LearntBehaviorController::from_config(root);
  return std::make_unique<PlaceholderController>(PlaceholderParams::from_config(root));
}

}  // namespace tacit::arbiter

#include "tacit/arbiter/conditions.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>

#include "tacit/geometry.hpp"

namespace tacit::arbiter {

namespace {

constexpr double kMaxDistanceM = 5.0;  // the field is 2 x 1.5 m: more is a unit slip
constexpr double kDefaultHalfAngleRad = 0.5;
constexpr double kDefaultEnemyBallRadiusM = 0.25;
constexpr double kDefaultBallComingSpeedMps = 0.3;
constexpr double kMaxSpeedMps = 5.0;
constexpr double kBallComingLateralM = 0.35;  // the ball's line passes this near the robot
constexpr double kMinTranslation = 0.05;      // |(forward, strafe)| below this is not moving

enum class Signature {
  kNone,              // name
  kOptionalDistance,  // name or name(d)
  kOptionalSpeed,     // name or name(v)
  kDistance,          // name(d)
  kDistanceAngle,     // name(d) or name(d, half_angle)
  kObjectDistance,    // name(object, d)
};

struct AtomSpec {
  std::string_view name;
  ConditionAtom atom;
  Signature signature;
};

constexpr std::array<AtomSpec, 12> kAtoms{{
    {"true", ConditionAtom::kTrue, Signature::kNone},
    {"false", ConditionAtom::kFalse, Signature::kNone},
    {"has_ball", ConditionAtom::kHasBall, Signature::kNone},
    {"closest_to_ball", ConditionAtom::kClosestToBall, Signature::kNone},
    {"teammate_has_ball", ConditionAtom::kTeammateHasBall, Signature::kNone},
    {"enemy_has_ball", ConditionAtom::kEnemyHasBall, Signature::kOptionalDistance},
    {"contesting_ball", ConditionAtom::kContestingBall, Signature::kNone},
    {"ball_known", ConditionAtom::kBallKnown, Signature::kNone},
    {"ball_coming", ConditionAtom::kBallComing, Signature::kOptionalSpeed},
    {"obstacle_ahead", ConditionAtom::kObstacleAhead, Signature::kDistanceAngle},
    {"distance_below", ConditionAtom::kDistanceBelow, Signature::kObjectDistance},
    {"goal_within", ConditionAtom::kGoalWithin, Signature::kDistance},
}};

std::string_view usage(Signature s) {
  switch (s) {
    case Signature::kNone:
      return "takes no arguments";
    case Signature::kOptionalDistance:
      return "takes an optional distance in metres";
    case Signature::kOptionalSpeed:
      return "takes an optional speed in metres per second";
    case Signature::kDistance:
      return "takes a distance in metres";
    case Signature::kDistanceAngle:
      return "takes a distance in metres and an optional half-angle in radians";
    case Signature::kObjectDistance:
      return "takes an object and a distance in metres, e.g. distance_below(ball, 0.5)";
  }
  return "";
}

enum class TokenKind { kIdentifier, kNumber, kOpen, kClose, kComma, kEnd };

struct Token {
  TokenKind kind = TokenKind::kEnd;
  std::string_view text;
  std::size_t column = 0;  // 1-based
  double number = 0;
};

bool is_identifier_start(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool is_identifier_char(char c) { return is_identifier_start(c) || (c >= '0' && c <= '9'); }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

}  // namespace

ConditionError::ConditionError(std::size_t column, const std::string& problem)
    : std::runtime_error("column " + std::to_string(column) + ": " + problem), column_(column) {}

double moving_direction_rad(double forward, double strafe) {
  if (std::hypot(forward, strafe) < kMinTranslation) return 0.0;
  return std::atan2(strafe, forward);
}

std::string condition_atom_names() {
  std::string out;
  for (const AtomSpec& a : kAtoms) {
    if (!out.empty()) out += ", ";
    out += a.name;
  }
  return out;
}

// Recursive descent straight into postfix.
class Condition::Parser {
 public:
  Parser(std::string_view text, std::vector<Op>& out) : text_(text), out_(out) { advance(); }

  void parse() {
    if (current_.kind == TokenKind::kEnd) throw ConditionError(1, "empty condition");
    expression();
    if (current_.kind != TokenKind::kEnd) {
      throw ConditionError(current_.column,
                           "expected 'and', 'or' or the end, found " + quoted(current_.text));
    }
  }

 private:
  void expression() {
    term();
    while (is_keyword("or")) {
      advance();
      term();
      out_.push_back(Op{.code = OpCode::kOr});
    }
  }

  void term() {
    factor();
    while (is_keyword("and")) {
      advance();
      factor();
      out_.push_back(Op{.code = OpCode::kAnd});
    }
  }

  void factor() {
    // factor() recurses on 'not' and '(': bound it, or a long enough text overflows the stack.
    if (++nesting_ > kMaxNesting) {
      throw ConditionError(current_.column, "nested more than " + std::to_string(kMaxNesting) +
                                                " deep ('not' and '(')");
    }
    struct Unnest {
      std::size_t& n;
      ~Unnest() { --n; }
    } unnest{nesting_};
    if (is_keyword("not")) {
      advance();
      factor();
      out_.push_back(Op{.code = OpCode::kNot});
      return;
    }
    if (current_.kind == TokenKind::kOpen) {
      const std::size_t open_column = current_.column;
      advance();
      expression();
      if (current_.kind != TokenKind::kClose) {
        throw ConditionError(current_.kind == TokenKind::kEnd ? open_column : current_.column,
                             current_.kind == TokenKind::kEnd
                                 ? "'(' is never closed"
                                 : "expected ')', found " + quoted(current_.text));
      }
      advance();
      return;
    }
    atom();
  }

  void atom() {
    const Token name = current_;
    if (name.kind == TokenKind::kEnd) {
      throw ConditionError(name.column, "the condition ends where a condition was expected");
    }
    if (name.kind != TokenKind::kIdentifier || is_keyword("and") || is_keyword("or")) {
      throw ConditionError(name.column,
                           "expected a condition (or 'not', '('), found " + quoted(name.text));
    }
    const auto spec = std::find_if(kAtoms.begin(), kAtoms.end(),
                                   [&](const AtomSpec& a) { return a.name == name.text; });
    if (spec == kAtoms.end()) {
      throw ConditionError(name.column, "unknown condition " + quoted(name.text) + " (expected " +
                                            condition_atom_names() + ")");
    }
    advance();
    std::vector<Token> args;
    if (current_.kind == TokenKind::kOpen) {
      advance();
      while (true) {
        if (current_.kind != TokenKind::kIdentifier && current_.kind != TokenKind::kNumber) {
          throw ConditionError(current_.column,
                               std::string(name.text) + " " + std::string(usage(spec->signature)));
        }
        args.push_back(current_);
        advance();
        if (current_.kind == TokenKind::kComma) {
          advance();
          continue;
        }
        if (current_.kind == TokenKind::kClose) {
          advance();
          break;
        }
        throw ConditionError(current_.column,
                             "expected ',' or ')' in the arguments of " + quoted(name.text));
      }
    }
    out_.push_back(make_atom(*spec, name, args));
  }

  static Op make_atom(const AtomSpec& spec, const Token& name, const std::vector<Token>& args) {
    auto wrong = [&]() -> ConditionError {
      return ConditionError(name.column,
                            std::string(name.text) + " " + std::string(usage(spec.signature)));
    };
    auto distance = [&](const Token& t) {
      if (t.kind != TokenKind::kNumber) throw wrong();
      if (!(t.number > 0 && t.number <= kMaxDistanceM)) {
        throw ConditionError(t.column, "distance " + std::string(t.text) + " of " +
                                           std::string(name.text) + " must be in (0, 5] metres");
      }
      return t.number;
    };
    Op op{.code = OpCode::kAtom, .atom = spec.atom};
    switch (spec.signature) {
      case Signature::kNone:
        if (!args.empty()) throw wrong();
        break;
      case Signature::kOptionalDistance:
        if (args.size() > 1) throw wrong();
        op.distance_m = args.empty() ? kDefaultEnemyBallRadiusM : distance(args[0]);
        break;
      case Signature::kOptionalSpeed:
        if (args.size() > 1) throw wrong();
        op.distance_m = kDefaultBallComingSpeedMps;  // a speed, in the distance slot
        if (!args.empty()) {
          const Token& a = args[0];
          if (a.kind != TokenKind::kNumber) throw wrong();
          if (!(a.number > 0 && a.number <= kMaxSpeedMps)) {
            throw ConditionError(a.column, "speed " + std::string(a.text) + " of " +
                                               std::string(name.text) + " must be in (0, 5] m/s");
          }
          op.distance_m = a.number;
        }
        break;
      case Signature::kDistance:
        if (args.size() != 1) throw wrong();
        op.distance_m = distance(args[0]);
        break;
      case Signature::kDistanceAngle:
        if (args.empty() || args.size() > 2) throw wrong();
        op.distance_m = distance(args[0]);
        op.half_angle_rad = kDefaultHalfAngleRad;
        if (args.size() == 2) {
          const Token& a = args[1];
          if (a.kind != TokenKind::kNumber) throw wrong();
          if (!(a.number > 0 && a.number <= kPi)) {
            throw ConditionError(a.column, "half-angle " + std::string(a.text) + " of " +
                                               std::string(name.text) +
                                               " must be in (0, pi] radians");
          }
          op.half_angle_rad = a.number;
        }
        break;
      case Signature::kObjectDistance: {
        if (args.size() != 2 || args[0].kind != TokenKind::kIdentifier) throw wrong();
        const auto object = parse_binding(args[0].text);
        if (!object) {
          throw ConditionError(args[0].column, "unknown object " + quoted(args[0].text) +
                                                   " (expected " + binding_names_list() + ")");
        }
        op.object = *object;
        op.distance_m = distance(args[1]);
        break;
      }
    }
    return op;
  }

  bool is_keyword(std::string_view word) const {
    return current_.kind == TokenKind::kIdentifier && current_.text == word;
  }

  void advance() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t')) ++pos_;
    Token t;
    t.column = pos_ + 1;
    if (pos_ == text_.size()) {
      t.kind = TokenKind::kEnd;
      t.text = "the end";
      current_ = t;
      return;
    }
    const char c = text_[pos_];
    const std::size_t start = pos_;
    if (is_identifier_start(c)) {
      while (pos_ < text_.size() && is_identifier_char(text_[pos_])) ++pos_;
      t.kind = TokenKind::kIdentifier;
    } else if (is_digit(c) || c == '.' || c == '-' || c == '+') {
      ++pos_;
      while (pos_ < text_.size() && (is_digit(text_[pos_]) || text_[pos_] == '.' ||
                                     text_[pos_] == 'e' || text_[pos_] == 'E' ||
                                     ((text_[pos_] == '-' || text_[pos_] == '+') &&
                                      (text_[pos_ - 1] == 'e' || text_[pos_ - 1] == 'E')))) {
        ++pos_;
      }
      t.kind = TokenKind::kNumber;
      const std::string_view digits = text_.substr(start, pos_ - start);
      const char* first = digits.data() + (digits.front() == '+' ? 1 : 0);
      const auto [end, ec] = std::from_chars(first, digits.data() + digits.size(), t.number);
      if (ec != std::errc() || end != digits.data() + digits.size() || !std::isfinite(t.number)) {
        throw ConditionError(t.column, "not a number: " + quoted(digits));
      }
    } else if (c == '(' || c == ')' || c == ',') {
      ++pos_;
      t.kind = c == '(' ? TokenKind::kOpen : c == ')' ? TokenKind::kClose : TokenKind::kComma;
    } else if (c == '&' || c == '|' || c == '!') {
      throw ConditionError(t.column, "unexpected " + quoted(std::string_view(&text_[pos_], 1)) +
                                         ": write 'and', 'or', 'not'");
    } else {
      throw ConditionError(t.column,
                           "unexpected character " + quoted(std::string_view(&text_[pos_], 1)));
    }
    t.text = text_.substr(start, pos_ - start);
    current_ = t;
  }

  static constexpr std::size_t kMaxNesting = 64;
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t nesting_ = 0;
  Token current_;
  std::vector<Op>& out_;
};

Condition Condition::parse(std::string_view text) {
  Condition c;
  c.text_ = std::string(text);
  Parser(text, c.program_).parse();
  std::size_t depth = 0;
  std::size_t deepest = 0;
  for (const Op& op : c.program_) {
    if (op.code == OpCode::kAtom) ++depth;
    if (op.code == OpCode::kAnd || op.code == OpCode::kOr) --depth;
    deepest = std::max(deepest, depth);
  }
  if (deepest > kMaxDepth) {
    throw ConditionError(1, "nested more than " + std::to_string(kMaxDepth) + " deep");
  }
  return c;
}

bool Condition::uses(ConditionAtom atom) const {
  return std::any_of(program_.begin(), program_.end(),
                     [&](const Op& op) { return op.code == OpCode::kAtom && op.atom == atom; });
}

bool Condition::evaluate(const ConditionContext& context) const noexcept {
  std::array<bool, kMaxDepth> stack{};
  std::size_t top = 0;  // number of values on the stack; parse() proved it stays in range
  for (const Op& op : program_) {
    switch (op.code) {
      case OpCode::kAtom:
        stack[top++] = evaluate_atom(op, context);
        break;
      case OpCode::kNot:
        stack[top - 1] = !stack[top - 1];
        break;
      case OpCode::kAnd:
        --top;
        stack[top - 1] = stack[top - 1] && stack[top];
        break;
      case OpCode::kOr:
        --top;
        stack[top - 1] = stack[top - 1] || stack[top];
        break;
    }
  }
  return top == 1 && stack[0];
}

bool Condition::evaluate_atom(const Op& op, const ConditionContext& context) noexcept {
  const world_model::WorldModel& world = context.world;
  const Pose2& me = world.self_pose();
  switch (op.atom) {
    case ConditionAtom::kTrue:
      return true;
    case ConditionAtom::kFalse:
      return false;
    case ConditionAtom::kHasBall:
      return world.holding_ball();
    case ConditionAtom::kClosestToBall:
      return world.closest_to_ball();
    case ConditionAtom::kTeammateHasBall:
      return world.teammate_has_ball();
    case ConditionAtom::kEnemyHasBall: {
      if (!world.ball() || world.holding_ball() || world.teammate_has_ball()) return false;
      const Vec2 ball = world.ball()->position;
      return std::any_of(world.opponents().begin(), world.opponents().end(),
                         [&](const world_model::Opponent& o) {
                           return (o.position - ball).norm() < op.distance_m;
                         });
    }
    case ConditionAtom::kContestingBall:
      return context.contest.contesting(world);
    case ConditionAtom::kBallKnown:
      return world.ball().has_value();
    case ConditionAtom::kBallComing: {
      if (!world.ball() || world.holding_ball() || world.teammate_has_ball()) return false;
      const Vec2 v = world.ball()->velocity;
      const double speed = v.norm();
      if (speed < op.distance_m) return false;
      const Vec2 to_me = me.position() - world.ball()->position;
      const double along = dot(to_me, v) / speed;
      const double lateral = std::abs(cross(to_me, v)) / speed;
      return along > 0 && lateral < kBallComingLateralM;
    }
    case ConditionAtom::kObstacleAhead: {
      auto ahead = [&](Vec2 other) {
        const Polar p = polar_from(me, other);
        return p.range < op.distance_m &&
               std::abs(wrap_angle(p.bearing - context.moving_direction_rad)) <= op.half_angle_rad;
      };
      for (const auto& t : world.teammates()) {
        if (ahead(t.pose.position())) return true;
      }
      for (const auto& o : world.opponents()) {
        if (ahead(o.position)) return true;
      }
      return false;
    }
    case ConditionAtom::kDistanceBelow: {
      const auto where = resolve(op.object, world);
      return where && (*where - me.position()).norm() < op.distance_m;
    }
    case ConditionAtom::kGoalWithin:
      return (world.field().enemy_goal(world.team()) - me.position()).norm() < op.distance_m;
  }
  return false;
}

}  // namespace tacit::arbiter

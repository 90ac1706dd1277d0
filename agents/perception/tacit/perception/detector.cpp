#include "tacit/perception/detector.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace tacit::perception {

namespace {

bool is_goal(const Landmark& lm) { return lm.name.rfind("goal_", 0) == 0; }
bool is_post(const Landmark& lm) { return lm.name.rfind("post_", 0) == 0; }

int overlap(const cv::Rect& a, const cv::Rect& b) {
  return std::min(a.x + a.width, b.x + b.width) - std::max(a.x, b.x);
}

}  // namespace

FieldModel with_goal_posts(FieldModel field) {
  const std::size_t n = field.landmarks.size();
  int id = 0;
  for (const Landmark& lm : field.landmarks) id = std::max(id, lm.id + 1);
  for (std::size_t i = 0; i < n; ++i) {
    const Landmark goal = field.landmarks[i];
    if (!is_goal(goal)) continue;
    for (double side : {1.0, -1.0}) {
      Landmark post;
      post.id = id++;
      post.name = "post_" + goal.top_colour + (side > 0 ? "_+y" : "_-y");
      post.position = {goal.position.x, goal.position.y + side * 0.5 * field.goal_width_m};
      post.top_colour = post.bottom_colour = goal.top_colour;
      post.radius_m = Appearance::post_half_width_m;
      post.height_m = field.wall_height_m;
      field.landmarks.push_back(post);
    }
  }
  return field;
}

Detector::Detector(const FieldModel& field, const CameraModel& camera, const ColourTable& table,
                   const DetectorParams& params)
    : field_(field), camera_(camera), table_(table), params_(params) {
  robot_ = table_.require("robot", "robot detection");
  orange_ = table_.require("orange", "ball detection");
  pink_ = table_.require("pink", "beacons");
  yellow_ = table_.require(team_name(Team::kYellow), "the yellow team's jerseys");
  blue_ = table_.require(team_name(Team::kBlue), "the blue team's jerseys");
  for (const Landmark& lm : field_.landmarks) {
    table_.require(lm.top_colour, lm.name);
    table_.require(lm.bottom_colour, lm.name);
  }
  for (int c : {robot_, orange_, pink_, yellow_, blue_})
    wanted_[static_cast<std::size_t>(c + 1)] = true;
  white_ = table_.index_of("white");  // without it, no lone posts (their outer side is a wall)
  posts_.resize(field_.landmarks.size());
  for (std::size_t g = 0; g < field_.landmarks.size(); ++g) {
    const Landmark& goal = field_.landmarks[g];
    if (!is_goal(goal)) continue;
    for (const Landmark& p : field_.landmarks) {
      if (!is_post(p) || p.top_colour != goal.top_colour ||
          std::abs(p.position.x - goal.position.x) > 1e-6) {
        continue;
      }
      (p.position.y > goal.position.y ? posts_[g].plus_y : posts_[g].minus_y) = p.id;
    }
  }
  // What a robot's feet stand on in the image: the carpet and its lines (or, with a table
  // that lacks them, anything that is not a colour the detector looks for).
  const int green = table_.index_of("green"), white = table_.index_of("white");
  for (std::size_t l = 0; l < floor_.size(); ++l) {
    floor_[l] = (green >= 0 || white >= 0)
                    ? (static_cast<int>(l) == green + 1 || static_cast<int>(l) == white + 1)
                    : !wanted_[l];
  }
  runs_.reserve(4096);
  blobs_.reserve(64);
  bottom_.resize(static_cast<std::size_t>(camera_.width_px));
  col_top_.resize(bottom_.size());
  col_bottom_.resize(bottom_.size());
  stretches_.reserve(16);
}

void Detector::detect(const cv::Mat& bgr, double head_pan_rad, Detections& out) {
  out.clear();
  if (bgr.empty() || bgr.type() != CV_8UC3 || bgr.cols != camera_.width_px ||
      bgr.rows != camera_.height_px) {
    return;
  }
  table_.classify(bgr, labels_);
  find_blobs();
  find_robots(head_pan_rad, out);  // first: their jerseys are not goals
  find_beacons(head_pan_rad, out);
  find_goals(head_pan_rad, out);
  find_ball(head_pan_rad, out);
}

// Connected blobs of the classes that matter, in one pass over the segmented image: runs of
// one class in a row, joined (8-connected) to the runs of the same class in the row above
// by union-find; then each blob's area, bounding box and centroid.
void Detector::find_blobs() {
  runs_.clear();
  const int w = labels_.cols, h = labels_.rows;
  auto find = [&](int i) {
    while (runs_[static_cast<std::size_t>(i)].parent != i) {
      auto& r = runs_[static_cast<std::size_t>(i)];
      r.parent = runs_[static_cast<std::size_t>(r.parent)].parent;
      i = r.parent;
    }
    return i;
  };
  int previous_begin = 0, previous_end = 0;
  for (int v = 0; v < h; ++v) {
    const auto* row = labels_.ptr<std::uint8_t>(v);
    const int begin = static_cast<int>(runs_.size());
    int j = previous_begin;
    for (int u = 0; u < w;) {
      const std::uint8_t l = row[u];
      if (!wanted_[l]) {
        ++u;
        continue;
      }
      int e = u + 1;
      while (e < w && row[e] == l) ++e;
      const int id = static_cast<int>(runs_.size());
      runs_.push_back({v, u, e - 1, l, id});
      // Runs above that touch this one (diagonals included).
      while (j < previous_end && runs_[static_cast<std::size_t>(j)].u1 < u - 1) ++j;
      for (int k = j; k < previous_end && runs_[static_cast<std::size_t>(k)].u0 <= e; ++k) {
        if (runs_[static_cast<std::size_t>(k)].label != l) continue;
        const int a = find(k), b = find(id);
        if (a != b) runs_[static_cast<std::size_t>(std::max(a, b))].parent = std::min(a, b);
      }
      u = e;
    }
    previous_begin = begin;
    previous_end = static_cast<int>(runs_.size());
  }
  blobs_.clear();
  blob_of_root_.assign(runs_.size(), -1);
  std::vector<double>& sums = sums_;
  sums.clear();
  for (std::size_t i = 0; i < runs_.size(); ++i) {
    Run& r = runs_[i];
    const int root = find(static_cast<int>(i));
    int& b = blob_of_root_[static_cast<std::size_t>(root)];
    if (b < 0) {
      b = static_cast<int>(blobs_.size());
      Blob blob;
      blob.cls = r.label - 1;
      blob.label = b;
      blob.box = cv::Rect(r.u0, r.v, 0, 0);
      blobs_.push_back(blob);
      sums.push_back(0);
      sums.push_back(0);
    }
    r.blob = b;
    Blob& blob = blobs_[static_cast<std::size_t>(b)];
    const int len = r.u1 - r.u0 + 1;
    blob.area += len;
    sums[2 * static_cast<std::size_t>(b)] += len * (0.5 * (r.u0 + r.u1) + 0.5);
    sums[2 * static_cast<std::size_t>(b) + 1] += len * (r.v + 0.5);
    const int x0 = std::min(blob.box.x, r.u0), y0 = std::min(blob.box.y, r.v);
    const int x1 = std::max(blob.box.x + blob.box.width, r.u1 + 1);
    const int y1 = std::max(blob.box.y + blob.box.height, r.v + 1);
    blob.box = cv::Rect(x0, y0, x1 - x0, y1 - y0);
  }
  for (std::size_t b = 0; b < blobs_.size(); ++b) {
    blobs_[b].cu = sums[2 * b] / blobs_[b].area;
    blobs_[b].cv = sums[2 * b + 1] / blobs_[b].area;
  }
}

double Detector::panel_range(double u, int v_top, int v_bottom, double z_top,
                             double z_bottom) const {
  const bool top_seen = v_top > 0, bottom_seen = v_bottom < camera_.height_px;
  const double tt = std::tan(camera_.elevation(u, v_top));
  const double tb = std::tan(camera_.elevation(u, v_bottom));
  if (top_seen && bottom_seen && tt - tb > 1e-6) return (z_top - z_bottom) / (tt - tb);
  if (bottom_seen && z_bottom < 0 && tb < -1e-6) return z_bottom / tb;
  if (top_seen && z_top > 0 && tt > 1e-6) return z_top / tt;
  if (top_seen && z_top < 0 && tt < -1e-6) return z_top / tt;
  return -1;
}

// A body blob may be several robots: one partly in front of another (their bodies meet in
// the image), or two side by side. Each robot is a stretch of columns whose body spans the
// same rows (a nearer robot reaches lower, and its top is lower too); a stretch wider than
// one robot at its range is robots side by side. A robot partly hidden by a nearer one or
// cut by the image's side has its centre half its width from its one whole edge.
void Detector::find_robots(double pan, Detections& out) {
  const double h = camera_.height_m;
  const int w = labels_.cols, rows = labels_.rows;
  const double z_top = Appearance::robot_body_top_m - h;
  const double z_bottom = Appearance::robot_body_bottom_m - h;
  constexpr int kUnknown = -1;
  int* top_of = col_top_.data();
  int* bottom_of = col_bottom_.data();
  constexpr int kStep_px = 2;  // rows: more than this between columns is another robot
  for (Blob& body : blobs_) {
    if (body.cls != robot_ || body.area < params_.min_robot_area_px) continue;
    body.used = true;
    for (Blob& b : blobs_) {
      if ((b.cls == yellow_ || b.cls == blue_) && !b.used &&
          overlap(b.box, body.box) >= std::min(b.box.width, body.box.width) / 2 &&
          std::abs(b.box.y + b.box.height - body.box.y) <= 3 &&
          b.box.width <= body.box.width + body.box.width / 2 + 2) {
        b.used = true;  // a jersey (wider: it has run into a goal of its colour behind)
      }
    }
    // Per column: the body's top and bottom rows (bottom unknown where the ball covers it).
    const int x0 = body.box.x, x1 = body.box.x + body.box.width;
    for (int u = x0; u < x1; ++u) top_of[u] = bottom_of[u] = kUnknown;
    for (const Run& r : runs_) {
      if (r.blob != body.label) continue;
      for (int u = r.u0; u <= r.u1; ++u) {
        if (top_of[u] == kUnknown) top_of[u] = r.v;
        bottom_of[u] = std::max(bottom_of[u], r.v);
      }
    }
    for (int u = x0; u < x1; ++u) {
      const int b = bottom_of[u];
      if (b >= 0 && b + 1 < rows && !floor_[labels_.at<std::uint8_t>(b + 1, u)]) {
        bottom_of[u] = kUnknown;  // not standing on the carpet there: something covers it
      }
    }
    // Stretches of columns.
    std::vector<Stretch>& st = stretches_;
    st.clear();
    int last_top = kUnknown, last_bottom = kUnknown;
    for (int u = x0; u < x1; ++u) {
      if (top_of[u] == kUnknown) continue;
      const bool step = !st.empty() && (std::abs(top_of[u] - last_top) > kStep_px ||
                                        (bottom_of[u] != kUnknown && last_bottom != kUnknown &&
                                         std::abs(bottom_of[u] - last_bottom) > kStep_px));
      if (st.empty() || step || u > st.back().b + 1) {
        st.push_back({u, u, top_of[u], bottom_of[u]});
      } else {
        Stretch& s = st.back();
        s.b = u;
        s.top = std::min(s.top, top_of[u]);
        if (bottom_of[u] != kUnknown) s.bottom = std::max(s.bottom, bottom_of[u]);
      }
      last_top = top_of[u];
      if (bottom_of[u] != kUnknown) last_bottom = bottom_of[u];
    }
    // A body's edges lean in the image (the camera looks down: upright edges converge below),
    // so beside a near robot a few columns show only its top corners (carpet under them) or
    // only its lower part: a stretch whose rows fit no robot standing on the carpet. Its
    // bottom row puts it at one range, its top row at another; taken whole (panel_range) it
    // is a small robot far away, a ghost. Such a stretch is part of the body it touches (it
    // joins the one nearest in rows, which keeps its own rows), or nothing.
    auto fits_a_robot = [&](const Stretch& s) {
      if (!params_.robot_rows_must_fit) return true;
      if (s.bottom == kUnknown || s.top <= 0 || s.bottom + 1 >= rows) return true;  // cut: unknown
      const double uc = 0.5 * (s.a + s.b + 1);
      const double tb = std::tan(camera_.elevation(uc, s.bottom + 1));
      if (tb > -1e-6) return true;
      const double r = z_bottom / tb;  // from its bottom alone
      const double az = camera_.azimuth(uc, s.bottom + 1);
      const auto top = camera_.project({r * std::cos(az), r * std::sin(az), z_top});
      if (!top) return true;
      const double span = s.bottom + 1 - s.top;
      return std::abs(top->y - s.top) <= 3.0 + 0.25 * span;
    };
    // Stretch i joins the neighbour (of those allowed) closest to it in rows, or nothing.
    auto absorb = [&](std::size_t i, bool has_l, bool has_r) {
      if (has_l || has_r) {
        const bool left = has_l && (!has_r || std::abs(st[i - 1].top - st[i].top) <=
                                                  std::abs(st[i + 1].top - st[i].top));
        Stretch& n = left ? st[i - 1] : st[i + 1];
        n.a = std::min(n.a, st[i].a);
        n.b = std::max(n.b, st[i].b);
      }
      st.erase(st.begin() + static_cast<std::ptrdiff_t>(i));
    };
    for (std::size_t i = 0; i < st.size();) {
      if (fits_a_robot(st[i])) {
        ++i;
        continue;
      }
      absorb(i, i > 0 && st[i - 1].b + 1 >= st[i].a,
             i + 1 < st.size() && st[i + 1].a <= st[i].b + 1);
      i = 0;
    }
    // Slivers, too narrow for a robot at their range (the smeared ends of a body, a robot
    // all but hidden), join the neighbour they are closest to in rows.
    auto range_of = [&](const Stretch& s) {
      return panel_range(0.5 * (s.a + s.b + 1), s.top, s.bottom == kUnknown ? rows : s.bottom + 1,
                         z_top, z_bottom);
    };
    for (std::size_t i = 0; i < st.size() && st.size() > 1;) {
      const double r = range_of(st[i]);
      const double min_width =
          r > 0 ? std::max(3.0, 0.3 * camera_.fx() * 2 * Appearance::robot_half_width_m / r) : 3.0;
      if (st[i].b - st[i].a + 1 >= min_width) {
        ++i;
        continue;
      }
      absorb(i, i > 0, i + 1 < st.size());
      i = 0;
    }
    for (std::size_t i = 0; i < st.size(); ++i) {
      const Stretch& s = st[i];
      if (s.bottom == kUnknown) continue;
      const double uc = 0.5 * (s.a + s.b + 1);
      const double r = panel_range(uc, s.top, s.bottom + 1, z_top, z_bottom);
      if (!in_range(r)) continue;
      const double width_px = camera_.fx() * 2 * Appearance::robot_half_width_m / r;
      // Hidden on a side: by a nearer robot next to it (lower in the image), or the border.
      const bool hidden_l =
          s.a == 0 || (i > 0 && st[i - 1].b + 1 >= s.a && st[i - 1].bottom != kUnknown &&
                       st[i - 1].bottom > s.bottom + kStep_px);
      const bool hidden_r =
          s.b == w - 1 || (i + 1 < st.size() && st[i + 1].a <= s.b + 1 &&
                           st[i + 1].bottom != kUnknown && st[i + 1].bottom > s.bottom + kStep_px);
      const int seen = s.b - s.a + 1;
      // Side by side at the same range: as many robots as fit.
      const int n =
          (hidden_l || hidden_r) ? 1 : std::max(1, static_cast<int>(std::lround(seen / width_px)));
      for (int k = 0; k < n; ++k) {
        const double a = s.a + seen * static_cast<double>(k) / n;
        const double b = s.a + seen * static_cast<double>(k + 1) / n;  // one past
        double u = 0.5 * (a + b);
        if (seen < width_px - 1 && hidden_l != hidden_r) {
          u = hidden_l ? b - 0.5 * width_px : a + 0.5 * width_px;
        }
        // The jersey: the band right above this part of the body.
        const int band_h = (s.bottom + 1 - s.top + 1) / 2;
        const cv::Rect band =
            cv::Rect(static_cast<int>(a), s.top - band_h,
                     std::max(1, static_cast<int>(b) - static_cast<int>(a)), band_h) &
            cv::Rect(0, 0, w, rows);
        int yellow = 0, blue = 0;
        for (int v = band.y; v < band.y + band.height; ++v) {
          const auto* row = labels_.ptr<std::uint8_t>(v);
          for (int c = band.x; c < band.x + band.width; ++c) {
            yellow += row[c] == yellow_ + 1;
            blue += row[c] == blue_ + 1;
          }
        }
        if (yellow == 0 && blue == 0) continue;  // whose is it? (jersey hidden)
        const Team team = blue > yellow ? Team::kBlue : Team::kYellow;
        const double vc = 0.5 * (s.top + s.bottom + 1);
        const double bearing = wrap_angle(camera_.azimuth(u, vc) + pan);
        const cv::Rect box(static_cast<int>(a), s.top,
                           std::max(1, static_cast<int>(b) - static_cast<int>(a)),
                           s.bottom + 1 - s.top);
        out.objects.push_back({false, team, bearing, r});
        out.sightings.push_back({Sighting::Kind::kRobot, -1, team, box, bearing, r});
      }
    }
  }
}

void Detector::find_beacons(double pan, Detections& out) {
  const double base = field_.wall_height_m - camera_.height_m;  // beacon bottom, above the camera
  for (Blob& p : blobs_) {
    if (p.cls != pink_ || p.area < params_.min_beacon_half_area_px) continue;
    Blob* best = nullptr;
    int best_overlap = 0;
    bool other_on_top = false;
    for (Blob& c : blobs_) {
      if ((c.cls != yellow_ && c.cls != blue_) || c.used ||
          c.area < params_.min_beacon_half_area_px) {
        continue;
      }
      const int o = overlap(p.box, c.box);
      if (o < std::min(p.box.width, c.box.width) / 2 || o <= best_overlap) continue;
      const bool above = c.cv < p.cv;
      const int gap =
          above ? p.box.y - (c.box.y + c.box.height) : c.box.y - (p.box.y + p.box.height);
      if (gap < -2 || gap > params_.max_stack_gap_px) continue;
      best = &c;
      best_overlap = o;
      other_on_top = above;
    }
    if (!best) continue;
    best->used = true;
    p.used = true;
    const std::string& other = table_.classes()[static_cast<std::size_t>(best->cls)].name;
    const std::string& pink = table_.classes()[static_cast<std::size_t>(pink_)].name;
    const std::string& top = other_on_top ? other : pink;
    const std::string& bottom = other_on_top ? pink : other;
    const Landmark* lm = nullptr;
    for (const Landmark& l : field_.landmarks) {
      if (!is_goal(l) && l.top_colour == top && l.bottom_colour == bottom) lm = &l;
    }
    if (!lm) continue;
    const cv::Rect box = p.box | best->box;
    const bool cut_l = box.x == 0, cut_r = box.x + box.width == labels_.cols;
    const bool top_seen = box.y > 0, bottom_seen = box.y + box.height < labels_.rows;
    // Cut by the image's side: its range from its height alone (both ends in view), its
    // centre half its width in from the edge that is in view.
    const bool cut = cut_l || cut_r;
    if ((cut_l && cut_r) || (cut && !(top_seen && bottom_seen))) continue;
    // Its top and bottom edges are its own, not where its slanted side (the camera looks
    // down) meets the image's: a few pixels wide.
    const Blob& upper = other_on_top ? *best : p;
    const Blob& lower = other_on_top ? p : *best;
    if (cut && (run_width(upper, upper.box.y) < 3 ||
                run_width(lower, lower.box.y + lower.box.height - 1) < 3)) {
      continue;
    }
    const double u = box.x + 0.5 * box.width;
    double r = panel_range(u, box.y, box.y + box.height, base + lm->height_m, base);
    if (!top_seen && !bottom_seen) {
      r = camera_.fx() * 2.0 * lm->radius_m / box.width;  // only its width is left
    }
    if (!in_range(r)) continue;
    // Its width must fit the range (else it is two things that happen to touch); a cut one
    // must show enough of itself that its edge is its own.
    const double expected_width = camera_.fx() * 2.0 * lm->radius_m / r;
    if (box.width > 1.6 * expected_width + 1.5) continue;
    if (cut ? box.width < std::max(3.0, 0.3 * expected_width)
            : box.width < 0.5 * expected_width - 1.5) {
      continue;
    }
    const double v_mid = box.y + 0.5 * box.height;
    double bearing = 0;
    if (cut) {
      const double half = std::atan2(lm->radius_m, r);
      bearing = cut_l ? camera_.azimuth(box.x + box.width, v_mid) + half
                      : camera_.azimuth(box.x, v_mid) - half;
    } else {
      bearing = camera_.azimuth(u, v_mid);
    }
    bearing = wrap_angle(bearing + pan);
    out.landmarks.push_back({lm->id, r, bearing});
    out.sightings.push_back({Sighting::Kind::kLandmark, lm->id, Team::kBlue, box, bearing, r});
  }
}

void Detector::find_goals(double pan, Detections& out) {
  for (std::size_t g = 0; g < field_.landmarks.size(); ++g) {
    const Landmark& lm = field_.landmarks[g];
    if (!is_goal(lm)) continue;
    const int cls = table_.index_of(lm.top_colour);
    Blob* goal = nullptr;
    for (Blob& b : blobs_) {
      if (b.cls == cls && !b.used && b.area >= params_.min_goal_area_px &&
          (!goal || b.area > goal->area)) {
        goal = &b;
      }
    }
    if (!goal) continue;
    goal->used = true;
    const cv::Rect& box = goal->box;
    int* bottom = bottom_.data();
    for (int u = box.x; u < box.x + box.width; ++u) bottom[u] = -1;
    for (const Run& r : runs_) {
      if (r.blob != goal->label) continue;
      for (int u = r.u0; u <= r.u1; ++u) bottom[u] = std::max(bottom[u], r.v);
    }
    // Both posts told apart: the goal's centre between them. Else the goal as a whole, else
    // the one post.
    PostSighting posts[2];
    find_posts(g, box, bottom, posts);
    if (posts[0].id >= 0 && posts[1].id >= 0) {
      auto at = [](const PostSighting& p) {
        return Vec2{p.range_m * std::cos(p.azimuth_rad), p.range_m * std::sin(p.azimuth_rad)};
      };
      const Vec2 centre = 0.5 * (at(posts[0]) + at(posts[1]));
      const double r = centre.norm();
      if (in_range(r)) {
        const double bearing = wrap_angle(centre.angle() + pan);
        out.landmarks.push_back({lm.id, r, bearing});
        out.sightings.push_back({Sighting::Kind::kLandmark, lm.id, Team::kBlue, box, bearing, r});
        continue;
      }
    }
    if (find_whole_goal(lm, box, bottom, pan, out)) continue;
    for (const PostSighting& p : posts) {
      if (p.id < 0) continue;
      const double bearing = wrap_angle(p.azimuth_rad + pan);
      out.landmarks.push_back({p.id, p.range_m, bearing});
      out.sightings.push_back(
          {Sighting::Kind::kLandmark, p.id, Team::kBlue, p.box, bearing, p.range_m});
    }
  }
  // A post close by, its foot below the image, may stand apart from the rest of its goal in
  // the image (the goal's floor between them): a blob of the goal's colour of its own that
  // reaches the image's bottom. Only such a post is looked for in it.
  for (std::size_t g = 0; g < field_.landmarks.size(); ++g) {
    const Landmark& lm = field_.landmarks[g];
    if (!is_goal(lm)) continue;
    const int cls = table_.index_of(lm.top_colour);
    for (Blob& b : blobs_) {
      if (b.cls != cls || b.used || b.area < params_.min_goal_area_px ||
          b.box.y + b.box.height != labels_.rows) {
        continue;
      }
      b.used = true;
      int* bottom = bottom_.data();
      for (int u = b.box.x; u < b.box.x + b.box.width; ++u) bottom[u] = -1;
      for (const Run& r : runs_) {
        if (r.blob != b.label) continue;
        for (int u = r.u0; u <= r.u1; ++u) bottom[u] = std::max(bottom[u], r.v);
      }
      PostSighting posts[2];
      find_posts(g, b.box, bottom, posts);
      for (const PostSighting& p : posts) {
        if (p.id < 0 || p.box.y + p.box.height < labels_.rows) continue;  // its foot in view
        bool known = false;
        for (const auto& o : out.landmarks) known = known || o.landmark_id == p.id;
        if (known) continue;
        const double bearing = wrap_angle(p.azimuth_rad + pan);
        out.landmarks.push_back({p.id, p.range_m, bearing});
        out.sightings.push_back(
            {Sighting::Kind::kLandmark, p.id, Team::kBlue, p.box, bearing, p.range_m});
      }
    }
  }
}

// Both posts: the lowest columns (the posts stand in front of the goal's back), the second
// beyond a dip, as far from the first on the carpet as the goal is wide.
bool Detector::find_whole_goal(const Landmark& lm, const cv::Rect& box, const int* bottom,
                               double pan, Detections& out) {
  if (box.x == 0 || box.x + box.width == labels_.cols) return false;  // a post may be cut off
  int u1 = box.x;
  for (int u = box.x; u < box.x + box.width; ++u) {
    if (bottom[u] > bottom[u1]) u1 = u;
  }
  auto plateau = [&](int u, double range_m, int& a, int& b) {
    post_plateau(box, bottom, u, range_m, a, b);
  };
  auto foot_range = [&](int u) {
    const auto g = camera_.ground_point(u + 0.5, bottom[u] + 1);
    return g ? g->norm() : 1.0;
  };
  int a1 = 0, b1 = 0;
  plateau(u1, foot_range(u1), a1, b1);
  if (bottom[u1] + 1 >= labels_.rows) return false;  // its foot is cut off
  const auto first = camera_.ground_point(0.5 * (a1 + b1 + 1), bottom[u1] + 1);
  if (!first) return false;
  // The other post: on either side, the lowest column beyond a dip; of the two, the one
  // that makes the goal as wide as it is. With no dip anywhere (far away, the back is
  // close behind the posts in the image) the blob's farther end.
  std::optional<Vec2> second;
  double best_error = 0.3 * field_.goal_width_m;
  auto consider = [&](int u2) {
    if (bottom[u2] < 0 || bottom[u2] + 1 >= labels_.rows) return;
    int a2 = 0, b2 = 0;
    plateau(u2, foot_range(u2), a2, b2);
    const auto p = camera_.ground_point(0.5 * (a2 + b2 + 1), bottom[u2] + 1);
    if (!p) return;
    const double error = std::abs((*p - *first).norm() - field_.goal_width_m);
    if (error < best_error) {
      best_error = error;
      second = p;
    }
  };
  bool any_dip = false;
  for (int dir : {-1, 1}) {
    const int end = dir < 0 ? box.x - 1 : box.x + box.width;
    int highest = bottom[u1], u2 = -1;
    for (int u = dir < 0 ? a1 - 1 : b1 + 1; u != end; u += dir) {
      if (bottom[u] < 0) continue;
      highest = std::min(highest, bottom[u]);
      if (bottom[u] > highest + 1 && (u2 < 0 || bottom[u] > bottom[u2])) u2 = u;
    }
    if (u2 >= 0) {
      any_dip = true;
      consider(u2);
    }
  }
  if (!any_dip) {
    const bool left = a1 - box.x > box.x + box.width - 1 - b1;
    const int far_end = left ? box.x : box.x + box.width - 1;
    // The blob also ends where something hides the rest of the goal (the keeper's body, or,
    // seen from beside the goal, its own side wall over the far side's foot): only a post's
    // edge, with the wall running on beyond it, is the other end of the goal.
    if ((far_end < a1 - 2 || far_end > b1 + 2) && post_edge_at(bottom, far_end, left ? -1 : 1)) {
      consider(far_end);
    }
  }
  if (!second) return false;
  const Vec2 centre = 0.5 * (*first + *second);
  const double r = centre.norm();
  if (!in_range(r)) return false;
  const double bearing = wrap_angle(centre.angle() + pan);
  out.landmarks.push_back({lm.id, r, bearing});
  out.sightings.push_back({Sighting::Kind::kLandmark, lm.id, Team::kBlue, box, bearing, r});
  return true;
}

bool Detector::post_edge_at(const int* bottom, int u, int dir) const {
  const int foot = bottom[u];
  const int rows = labels_.rows, cols = labels_.cols;
  if (white_ < 0 || foot < 0 || foot + 1 >= rows) return false;
  const std::uint8_t goal_label = labels_.at<std::uint8_t>(foot, u);
  if (!floor_[labels_.at<std::uint8_t>(foot + 1, u)]) return false;
  const auto g = camera_.ground_point(u + 0.5, foot + 1);
  if (!g) return false;
  const double h = camera_.height_m, wall = field_.wall_height_m;
  const auto top = camera_.project({g->x, g->y, 0.7 * wall - h});
  const auto low = camera_.project({g->x, g->y, 0.3 * wall - h});
  if (!top || !low) return false;
  const int v0 = std::max(0, static_cast<int>(std::floor(top->y)));
  const int v1 = std::min(foot, static_cast<int>(std::ceil(low->y)));
  if (v1 < v0) return false;
  constexpr int kBeyond_px = 4;  // columns beyond the edge that must show the wall
  if (u + dir * kBeyond_px < 0 || u + dir * kBeyond_px >= cols) return false;
  int post = 0;
  for (int v = v0; v <= v1; ++v) post += labels_.at<std::uint8_t>(v, u) == goal_label;
  const int n = v1 - v0 + 1;
  const int white = count_white(std::min(u + dir, u + dir * kBeyond_px),
                                std::max(u + dir, u + dir * kBeyond_px), v0, v1);
  return post >= 0.6 * n && white >= 0.5 * kBeyond_px * n;
}

// A post's columns: around u, as low as it, no wider than a post at `range_m`.
void Detector::post_plateau(const cv::Rect& box, const int* bottom, int u, double range_m, int& a,
                            int& b) const {
  const int max_width =
      1 + static_cast<int>(camera_.fx() * 2 * Appearance::post_half_width_m / range_m);
  a = b = u;
  for (bool grew = true; grew && b - a + 1 < max_width;) {
    grew = false;
    if (a > box.x && bottom[a - 1] >= bottom[u]) --a, grew = true;
    if (b - a + 1 < max_width && b < box.x + box.width - 1 && bottom[b + 1] >= bottom[u]) {
      ++b, grew = true;
    }
  }
}

int Detector::run_width(const Blob& blob, int v) const {
  int widest = 0;
  for (const Run& r : runs_) {
    if (r.v == v && r.blob == blob.label) widest = std::max(widest, r.u1 - r.u0 + 1);
  }
  return widest;
}

int Detector::count_white(int u0, int u1, int v0, int v1) const {
  u0 = std::max(u0, 0), v0 = std::max(v0, 0);
  u1 = std::min(u1, labels_.cols - 1), v1 = std::min(v1, labels_.rows - 1);
  const auto white = static_cast<std::uint8_t>(white_ + 1);
  int n = 0;
  for (int v = v0; v <= v1; ++v) {
    const auto* row = labels_.ptr<std::uint8_t>(v);
    for (int u = u0; u <= u1; ++u) n += row[u] == white;
  }
  return n;
}

// Seen from the field, a goal's posts stand at the ends of the goal line, each with the
// field's wall running on from its outer side and the goal's inside (its floor, sides and
// back) on the other. A post is a column of the goal's colour standing on the carpet whose
// outer side is the white wall from its foot up; the edge between them (a clear one, where
// the inner side is the goal's colour or its floor) places the post's centre half a post's
// width in, and its foot gives the range. Which post it is, the side the wall is on says.
void Detector::find_posts(std::size_t goal_index, const cv::Rect& box, const int* bottom,
                          PostSighting (&found)[2]) {
  const GoalPosts& ids = posts_[goal_index];
  if (white_ < 0 || ids.plus_y < 0 || ids.minus_y < 0) return;
  const Landmark& goal = field_.landmarks[goal_index];
  const int cols = labels_.cols, rows = labels_.rows;
  const double h = camera_.height_m, wall = field_.wall_height_m;
  const auto goal_label = static_cast<std::uint8_t>(table_.index_of(goal.top_colour) + 1);
  const int green_label = table_.index_of("green") + 1;  // 0: none
  auto goal_share = [&](int u, int v0, int v1) {
    int n = 0;
    for (int v = v0; v <= v1; ++v) n += labels_.at<std::uint8_t>(v, u) == goal_label;
    return static_cast<double>(n) / (v1 - v0 + 1);
  };
  for (int wall_left = 1; wall_left >= 0; --wall_left) {
    const int dir = wall_left ? 1 : -1;  // from the outer edge inwards
    const int first = wall_left ? box.x : box.x + box.width - 1;
    const int last = wall_left ? box.x + box.width - 1 : box.x;
    for (int u = first; u != last + dir; u += dir) {
      if (bottom[u] < 0) continue;
      // The post's foot: the lowest row within two posts' widths inwards (its edge leans:
      // the camera looks down), the width from the range that foot gives, twice over.
      int foot_u = u;
      for (int pass = 0; pass < 2; ++pass) {
        const auto g = camera_.ground_point(foot_u + 0.5, bottom[foot_u] + 1);
        const double range = g ? std::max(0.1, g->norm()) : 0.1;
        const int reach = 2 + static_cast<int>(std::ceil(2 * camera_.fx() * 2 *
                                                         Appearance::post_half_width_m / range));
        for (int k = 0; k <= reach; ++k) {
          const int c = u + dir * k;
          if (c < box.x || c >= box.x + box.width) break;
          if (bottom[c] > bottom[foot_u]) foot_u = c;
        }
      }
      const int foot = bottom[foot_u];
      std::optional<Vec2> g;
      if (foot + 1 < rows) {
        if (!floor_[labels_.at<std::uint8_t>(foot + 1, foot_u)]) continue;
        g = camera_.ground_point(foot_u + 0.5, foot + 1);
      } else {
        g = cut_post_foot(u, -dir, goal_label);  // close by, its foot below the image
      }
      if (!g) continue;
      const double r = g->norm();
      if (!in_range(r) || r < 0.15 || r > params_.max_post_range_m) continue;
      // The post's rows between 30 % and 70 % of its height (of a post cut by the image's
      // bottom, those in view up to 90 %: close by, little more than its top is).
      const bool cut = foot + 1 >= rows;
      const auto top = camera_.project({g->x, g->y, (cut ? 0.9 : 0.7) * wall - h});
      const auto low = camera_.project({g->x, g->y, 0.3 * wall - h});
      if (!top || !low) continue;
      const int v0 = static_cast<int>(std::floor(top->y));
      const int v1 = std::min(rows - 1, static_cast<int>(std::ceil(low->y)));
      if (v0 < 0 || v1 > foot || (!cut && v1 == foot) || v1 - v0 < (cut ? 3 : 0)) continue;
      const double width_px = camera_.fx() * 2 * Appearance::post_half_width_m / r;
      const int w = std::max(1, static_cast<int>(std::lround(width_px)));
      // Its outer edge in each of those rows (it leans: the camera looks down), near u.
      double edge_sum = 0;
      int edge_rows = 0;
      for (int v = v0; v <= v1; ++v) {
        const auto* row = labels_.ptr<std::uint8_t>(v);
        for (int k = -3; k <= 3; ++k) {
          const int c = u + dir * k;
          if (c < 1 || c >= cols - 1) break;
          if (row[c] == goal_label && row[c - dir] != goal_label) {
            edge_sum += wall_left ? c : c + 1;  // the pixel boundary
            ++edge_rows;
            break;
          }
        }
      }
      if (2 * edge_rows < v1 - v0 + 1) continue;
      const double edge = edge_sum / edge_rows;
      const int e = static_cast<int>(std::lround(edge)) - (wall_left ? 0 : 1);  // first post column
      // Its sides and what lies beyond them in view.
      const int outer = e - dir * 5, inner = e + dir * (w + 4);
      if (std::min(outer, inner) < 0 || std::max(outer, inner) >= cols) continue;
      const int n = 4 * (v1 - v0 + 1);
      const int white_out =
          count_white(std::min(e - dir * 2, outer), std::max(e - dir * 2, outer), v0, v1);
      const int white_in = count_white(std::min(e + dir * (w + 1), inner),
                                       std::max(e + dir * (w + 1), inner), v0, v1);
      double post_share = 0;
      for (int k = 0; k < w; ++k) post_share += goal_share(e + dir * k, v0, v1) / w;
      if (post_share < 0.6 || white_out < 0.5 * n || white_in > 0.2 * n) continue;
      // The wall beyond the outer side runs on along the goal line, as high as the post: the
      // carpet showing within a post's width (at the range the foot gives) out in most of
      // those rows is beyond a side wall's outer face seen edge-on, a narrow strip. That is
      // the goal's back corner seen over the end wall, the post wholly below the image (close
      // by): the range would be the back's, twice the post's.
      if (green_label > 0 && !cut) {
        const int span = std::max(4, w);
        int on_carpet = 0;
        for (int v = v0; v <= v1; ++v) {
          const auto* row = labels_.ptr<std::uint8_t>(v);
          for (int k = 1; k <= 1 + span; ++k) {
            const int c = e - dir * k;
            if (c < 0 || c >= cols) break;
            if (row[c] == green_label) {
              ++on_carpet;
              break;
            }
          }
        }
        if (2 * on_carpet > v1 - v0 + 1) continue;
      }
      const double half = std::atan2(Appearance::post_half_width_m, r);
      const double azimuth = camera_.azimuth(edge, 0.5 * (v0 + v1 + 1)) - dir * half;
      // From the field, +y is to the left of the goal at +x, to the right of the goal at -x.
      const bool plus_y = (wall_left == 1) == (goal.position.x > 0);
      PostSighting& f = found[plus_y ? 0 : 1];
      f.id = plus_y ? ids.plus_y : ids.minus_y;
      f.range_m = r;
      f.azimuth_rad = azimuth;
      f.box = cv::Rect(std::min(e, e + dir * (w - 1)), v0, w, foot + 1 - v0);
      break;  // the outermost edge of this kind
    }
  }
}

std::optional<Vec2> Detector::cut_post_foot(int u, int out, std::uint8_t goal_label) const {
  const int rows = labels_.rows, cols = labels_.cols;
  if (white_ < 0) return std::nullopt;
  const auto white = static_cast<std::uint8_t>(white_ + 1);
  // In the lowest rows: the wall beyond its outer edge, the goal's inside (not white) beyond
  // its inner one; its width there gives the range.
  constexpr int kRows = 12;
  const int max_px = static_cast<int>(camera_.fx() * 2 * Appearance::post_half_width_m / 0.12);
  int widths[kRows];
  int n = 0;
  double edge_sum = 0;
  for (int v = rows - kRows; v < rows; ++v) {
    const auto* row = labels_.ptr<std::uint8_t>(v);
    int c = u + 3 * out;
    if (c < 0 || c >= cols || row[c] != white) continue;
    while (c - out >= 0 && c - out < cols && row[c - out] == white) c -= out;
    const int a = c - out;  // the post's outer column
    int b = a;
    while (b - out >= 0 && b - out < cols && row[b - out] == goal_label) b -= out;
    if (a < 0 || a >= cols || row[a] != goal_label) continue;
    const int beyond = b - out;
    if (beyond < 0 || beyond >= cols || row[beyond] == white) continue;
    const int w = std::abs(b - a) + 1;
    if (w > max_px) continue;
    int k = n++;  // kept sorted
    for (; k > 0 && widths[k - 1] > w; --k) widths[k] = widths[k - 1];
    widths[k] = w;
    edge_sum += out < 0 ? a : a + 1;  // the pixel boundary on the outer side
  }
  if (4 * n < 3 * kRows) return std::nullopt;
  // Upright, it is as wide in each of those rows; a run that takes in the goal's side wall
  // (its foot slants across the rows) is not.
  if (widths[n - 1] - widths[0] > 2) return std::nullopt;
  // The width gives the depth along the camera's axis (the post's lowest part in view is well
  // below the eye: the range is less); the ray through those rows turns it into the range.
  const double edge = edge_sum / n;
  // (It faces the eye: off the image's centre it looks wider by 1 / cos of its angle there.)
  const double centre = edge - 0.5 * out * widths[n / 2];
  const double cos_off = camera_.fx() / std::hypot(camera_.fx(), centre - camera_.cx());
  const double depth = camera_.fx() * 2 * Appearance::post_half_width_m / (widths[n / 2] * cos_off);
  const Vec3 ray = camera_.ray(centre, rows - 0.5 * kRows);
  const double r = depth * std::hypot(ray.x, ray.y);
  // The foot must be below the image: nearer than the carpet the bottom row shows.
  const auto bottom_row = camera_.ground_point(edge, rows);
  if (!bottom_row || r > 1.15 * bottom_row->norm()) return std::nullopt;
  const double az = camera_.azimuth(edge, rows - 0.5 * kRows);
  return Vec2{r * std::cos(az), r * std::sin(az)};
}

void Detector::find_ball(double pan, Detections& out) {
  const Blob* ball = nullptr;
  for (const Blob& b : blobs_) {
    if (b.cls != orange_ || b.area < params_.min_ball_area_px) continue;
    const bool cut = b.box.x == 0 || b.box.y == 0 || b.box.x + b.box.width == labels_.cols ||
                     b.box.y + b.box.height == labels_.rows;
    const double aspect = static_cast<double>(b.box.width) / b.box.height;
    if (!cut && (aspect < 0.5 || aspect > 2.0)) continue;  // a seam, not a ball
    if (!ball || b.area > ball->area) ball = &b;
  }
  if (!ball) return;
  const double h = camera_.height_m;
  double r = -1;
  if (ball->box.y + ball->box.height < labels_.rows) {
    const double e = camera_.elevation(ball->cu, ball->cv);  // the centre, a radius up
    if (e < -1e-6) r = (h - Appearance::ball_radius_m) / std::tan(-e);
  } else if (ball->box.y > 0) {
    const double e = camera_.elevation(ball->cu, ball->box.y);  // the top, cut below
    if (e < -1e-6) r = (h - 2 * Appearance::ball_radius_m) / std::tan(-e);
  }
  if (!in_range(r)) return;
  const double bearing = wrap_angle(camera_.azimuth(ball->cu, ball->cv) + pan);
  out.objects.push_back({true, Team::kBlue, bearing, r});
  out.sightings.push_back({Sighting::Kind::kBall, -1, Team::kBlue, ball->box, bearing, r});
}

}  // namespace tacit::perception

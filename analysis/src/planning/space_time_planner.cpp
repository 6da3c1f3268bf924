// SPDX-License-Identifier: MIT
#include <collmap/analysis/planning/space_time_planner.hpp>

#include <collmap/analysis/avoidance/speed_reduction.hpp>
#include <collmap/analysis/avoidance/time_delay.hpp>
#include <collmap/analysis/regions/general_region.hpp>
#include <collmap/core/error.hpp>
#include <collmap/core/piecewise_linear_timing.hpp>
#include <collmap/core/velocity_profile.hpp>
#include <collmap/paths/polyline_path.hpp>
#include <collmap/paths/spline_path.hpp>
#include <collmap/shapes/proximity_query.hpp>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/Planner.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/TimeStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/sst/SST.h>
#include <ompl/config.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <sstream>

namespace collmap::analysis {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

// ---------------------------------------------------------------------------------------------
// The OMPL problem

std::string ompl_version() {
  return std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." +
         std::to_string(OMPL_PATCH_VERSION);
}

const std::vector<std::string>& space_time_planners() {
  static const std::vector<std::string> names{"RRTConnect", "RRT", "RRTstar",
                                              "KPIECE1",    "SST", "EST"};
  return names;
}

namespace {

// A 32-bit seed from the run's seed and two counters (splitmix64 finalizer).
std::uint32_t mix_seed(std::uint32_t seed, std::uint32_t round, std::uint32_t stream) {
  std::uint64_t z = (static_cast<std::uint64_t>(seed) << 32) ^
                    (static_cast<std::uint64_t>(round) * 0x9E3779B97F4A7C15ULL) ^
                    (static_cast<std::uint64_t>(stream) * 0xBF58476D1CE4E5B9ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  return static_cast<std::uint32_t>(z & 0xFFFFFFFFULL);
}

// The fixed data of one planning round, shared by the OMPL objects below.
struct Problem {
  SpaceTimeChecker* checker = nullptr;
  Vec2 lo = Vec2::Zero(), hi = Vec2::Zero();  // xy bounds, m
  SpaceTimePoint start;                       // at the start time
  Vec2 goal = Vec2::Zero();
  double goal_from = 0.0;  // earliest admissible arrival, s
  double bound = 0.0;      // latest admissible arrival, s
  double vmax = 0.0;       // m/s
};

SpaceTimePoint to_point(const ob::State* s) {
  const auto* c = s->as<ob::CompoundState>();
  const auto* xy = c->as<ob::RealVectorStateSpace::StateType>(0);
  return {xy->values[0], xy->values[1], c->as<ob::TimeStateSpace::StateType>(1)->position};
}

void set_point(ob::State* s, const SpaceTimePoint& p) {
  auto* c = s->as<ob::CompoundState>();
  auto* xy = c->as<ob::RealVectorStateSpace::StateType>(0);
  xy->values[0] = p.x;
  xy->values[1] = p.y;
  c->as<ob::TimeStateSpace::StateType>(1)->position = p.t;
}

class Validity final : public ob::StateValidityChecker {
 public:
  Validity(const ob::SpaceInformationPtr& si, const Problem* pb)
      : ob::StateValidityChecker(si), pb_(pb) {}
  bool isValid(const ob::State* state) const override {
    return si_->satisfiesBounds(state) && pb_->checker->state_valid(to_point(state));
  }

 private:
  const Problem* pb_;
};

class DirectedMotion final : public ob::MotionValidator {
 public:
  DirectedMotion(const ob::SpaceInformationPtr& si, const Problem* pb)
      : ob::MotionValidator(si), pb_(pb) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool ok = si_->satisfiesBounds(s2) &&
                    pb_->checker->motion_valid(to_point(s1), to_point(s2));
    ok ? ++valid_ : ++invalid_;
    return ok;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    double fraction = 0.0;
    const bool ok = si_->satisfiesBounds(s2) &&
                    pb_->checker->motion_valid(to_point(s1), to_point(s2), fraction);
    if (ok) {
      ++valid_;
      return true;
    }
    ++invalid_;
    fraction = std::clamp(fraction, 0.0, 1.0);
    if (last_valid.first != nullptr) {
      si_->getStateSpace()->interpolate(s1, s2, fraction, last_valid.first);
    }
    last_valid.second = fraction;
    return false;
  }

 private:
  const Problem* pb_;
};

// Uniform samples of the space-time cone: reachable from the start at vmax and able to reach
// the goal by the bound.
class ConeSampler final : public ob::StateSampler {
 public:
  ConeSampler(const ob::StateSpace* space, const Problem* pb, std::uint32_t seed)
      : ob::StateSampler(space), pb_(pb) {
    rng_.setLocalSeed(seed);
  }
  void sampleUniform(ob::State* state) override {
    const Problem& pb = *pb_;
    for (int attempt = 0; attempt < 64; ++attempt) {
      const double x = rng_.uniformReal(pb.lo.x(), pb.hi.x());
      const double y = rng_.uniformReal(pb.lo.y(), pb.hi.y());
      const double t_lo = pb.start.t + std::hypot(x - pb.start.x, y - pb.start.y) / pb.vmax;
      const double t_hi = pb.bound - std::hypot(pb.goal.x() - x, pb.goal.y() - y) / pb.vmax;
      if (t_lo <= t_hi) {
        set_point(state, {x, y, rng_.uniformReal(t_lo, t_hi)});
        return;
      }
    }
    // The cone is thin (a tight bound): a point of the straight start-goal segment.
    const double u = rng_.uniform01();
    const double x = pb.start.x + u * (pb.goal.x() - pb.start.x);
    const double y = pb.start.y + u * (pb.goal.y() - pb.start.y);
    const double t_lo = pb.start.t + std::hypot(x - pb.start.x, y - pb.start.y) / pb.vmax;
    set_point(state, {x, y, std::min(pb.bound, t_lo + rng_.uniform01() * std::max(0.0, pb.bound - t_lo))});
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    const SpaceTimePoint c = to_point(near);
    near_sample(state, c, rng_.uniformReal(-distance, distance),
                rng_.uniformReal(-distance, distance), rng_.uniformReal(-distance, distance));
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) override {
    const SpaceTimePoint c = to_point(mean);
    near_sample(state, c, rng_.gaussian(0.0, std_dev), rng_.gaussian(0.0, std_dev),
                rng_.gaussian(0.0, std_dev));
  }

 private:
  // Offsets in metres; time is weighted by vmax in the metric, so dt = dtm / vmax.
  void near_sample(ob::State* state, const SpaceTimePoint& c, double dx, double dy, double dtm) {
    const Problem& pb = *pb_;
    set_point(state, {std::clamp(c.x + dx, pb.lo.x(), pb.hi.x()),
                      std::clamp(c.y + dy, pb.lo.y(), pb.hi.y()),
                      std::clamp(c.t + dtm / pb.vmax, pb.start.t, pb.bound)});
  }
  const Problem* pb_;
};

// The goal: the path's end at an arrival time in [goal_from, bound].
class SpaceTimeGoal final : public ob::GoalSampleableRegion {
 public:
  SpaceTimeGoal(const ob::SpaceInformationPtr& si, const Problem* pb, std::uint32_t seed)
      : ob::GoalSampleableRegion(si), pb_(pb) {
    rng_.setLocalSeed(seed);
    setThreshold(1e-9);
  }
  double distanceGoal(const ob::State* state) const override {
    const SpaceTimePoint p = to_point(state);
    const double late = std::max({0.0, pb_->goal_from - p.t, p.t - pb_->bound});
    return std::hypot(p.x - pb_->goal.x(), p.y - pb_->goal.y()) + pb_->vmax * late;
  }
  void sampleGoal(ob::State* state) const override {
    set_point(state, {pb_->goal.x(), pb_->goal.y(), rng_.uniformReal(pb_->goal_from, pb_->bound)});
  }
  unsigned int maxSampleCount() const override { return std::numeric_limits<unsigned int>::max(); }

 private:
  const Problem* pb_;
  mutable ompl::RNG rng_;
};

// Projection (x, y, vmax t) with fixed cells, for KPIECE1.
class SpaceTimeProjection final : public ob::ProjectionEvaluator {
 public:
  SpaceTimeProjection(const ob::StateSpace* space, const Problem* pb)
      : ob::ProjectionEvaluator(space), pb_(pb) {}
  unsigned int getDimension() const override { return 3; }
  void project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> projection) const override {
    const SpaceTimePoint p = to_point(state);
    projection[0] = p.x;
    projection[1] = p.y;
    projection[2] = pb_->vmax * p.t;
  }
  void defaultCellSizes() override {
    cellSizes_ = {std::max(1e-3, (pb_->hi.x() - pb_->lo.x()) / 20.0),
                  std::max(1e-3, (pb_->hi.y() - pb_->lo.y()) / 20.0),
                  std::max(1e-3, pb_->vmax * (pb_->bound - pb_->start.t) / 20.0)};
  }

 private:
  const Problem* pb_;
};

// Cost of a motion = the time it takes, so costs add up to the arrival time. Any solution
// satisfies it (the threshold is infinite): optimizing planners stop at their first solution,
// and anytime planning lowers the time bound instead.
class ArrivalObjective final : public ob::OptimizationObjective {
 public:
  explicit ArrivalObjective(const ob::SpaceInformationPtr& si) : ob::OptimizationObjective(si) {
    description_ = "arrival time";
    setCostThreshold(ob::Cost(kInf));
  }
  ob::Cost stateCost(const ob::State*) const override { return identityCost(); }
  ob::Cost motionCost(const ob::State* s1, const ob::State* s2) const override {
    return ob::Cost(std::abs(to_point(s2).t - to_point(s1).t));
  }
};

// A planner whose own random numbers come from a local seed.
template <class P>
class Seeded final : public P {
 public:
  Seeded(const ob::SpaceInformationPtr& si, std::uint32_t seed) : P(si) {
    this->rng_.setLocalSeed(seed);
  }
};

template <class P>
ob::PlannerPtr seeded(const ob::SpaceInformationPtr& si, std::uint32_t seed, double range) {
  auto p = std::make_shared<Seeded<P>>(si, seed);
  if (range > 0.0) p->setRange(range);
  return p;
}

ob::PlannerPtr make_planner(const std::string& name, const ob::SpaceInformationPtr& si,
                            std::uint32_t seed, double range) {
  if (name == "RRTConnect") return seeded<og::RRTConnect>(si, seed, range);
  if (name == "RRT") return seeded<og::RRT>(si, seed, range);
  if (name == "RRTstar") return seeded<og::RRTstar>(si, seed, range);
  if (name == "KPIECE1") return seeded<og::KPIECE1>(si, seed, range);
  if (name == "SST") return seeded<og::SST>(si, seed, range);
  if (name == "EST") return seeded<og::EST>(si, seed, range);
  return nullptr;
}

void silence_ompl() {
  static std::once_flag once;
  std::call_once(once, [] { ompl::msg::noOutputHandler(); });
}

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// One planner run with time bound pb.bound; the exact solution's waypoints, or none.
std::optional<std::vector<SpaceTimePoint>> plan_round(const std::string& planner_name,
                                                      Problem& pb, std::uint32_t seed,
                                                      std::uint32_t round, double seconds,
                                                      double range) {
  auto r2 = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, pb.lo.x());
  bounds.setLow(1, pb.lo.y());
  bounds.setHigh(0, pb.hi.x());
  bounds.setHigh(1, pb.hi.y());
  r2->setBounds(bounds);
  auto time = std::make_shared<ob::TimeStateSpace>();
  time->setBounds(pb.start.t, pb.bound);
  auto space = std::make_shared<ob::CompoundStateSpace>();
  space->addSubspace(r2, 1.0);
  space->addSubspace(time, pb.vmax);  // a second of time weighs vmax metres
  space->lock();
  auto samplers = std::make_shared<std::uint32_t>(0);
  space->setStateSamplerAllocator([&pb, seed, round, samplers](const ob::StateSpace* s) {
    return std::make_shared<ConeSampler>(s, &pb, mix_seed(seed, round, 1000u + (*samplers)++));
  });
  space->registerDefaultProjection(std::make_shared<SpaceTimeProjection>(space.get(), &pb));

  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<Validity>(si, &pb));
  si->setMotionValidator(std::make_shared<DirectedMotion>(si, &pb));
  si->setup();

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start(space);
  set_point(start.get(), pb.start);
  pdef->addStartState(start);
  pdef->setGoal(std::make_shared<SpaceTimeGoal>(si, &pb, mix_seed(seed, round, 1)));
  pdef->setOptimizationObjective(std::make_shared<ArrivalObjective>(si));

  ob::PlannerPtr planner = make_planner(planner_name, si, mix_seed(seed, round, 0), range);
  planner->setProblemDefinition(pdef);
  planner->setup();
  const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(seconds));
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !pdef->hasExactSolution()) return std::nullopt;
  auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  std::vector<SpaceTimePoint> out;
  for (const ob::State* s : path->getStates()) {
    const SpaceTimePoint p = to_point(s);
    if (!out.empty() && p.x == out.back().x && p.y == out.back().y && p.t == out.back().t) continue;
    out.push_back(p);
  }
  if (out.size() < 2) return std::nullopt;
  return out;
}

// Greedy shortcutting: from each kept waypoint, jump to the farthest later one that the checker
// connects directly (consecutive raw waypoints always connect: the planner checked them).
std::vector<SpaceTimePoint> shortcut(const std::vector<SpaceTimePoint>& raw,
                                     SpaceTimeChecker& checker) {
  std::vector<SpaceTimePoint> out{raw.front()};
  std::size_t i = 0;
  while (i + 1 < raw.size()) {
    std::size_t j = raw.size() - 1;
    while (j > i + 1 && !checker.motion_valid(raw[i], raw[j])) --j;
    out.push_back(raw[j]);
    i = j;
  }
  return out;
}

// The planning space: the workspace, or the box around every path and obstacle, widened.
void automatic_bounds(const Robot& low, const Surroundings& around, Vec2& lo, Vec2& hi) {
  if (around.workspace) {
    lo = around.workspace->min;
    hi = around.workspace->max;
    return;
  }
  lo = Vec2::Constant(kInf);
  hi = Vec2::Constant(-kInf);
  auto add = [&](const Vec3& p, double r) {
    lo = lo.cwiseMin(Vec2(p.x() - r, p.y() - r));
    hi = hi.cwiseMax(Vec2(p.x() + r, p.y() + r));
  };
  auto add_path = [&](const paths::Path& path, double r) {
    for (int i = 0; i <= 64; ++i) add(path.point(i / 64.0), r);
  };
  add_path(*low.path, 0.0);
  for (const Robot* h : around.higher) add_path(*h->path, h->body.radius_about_z());
  if (around.obstacles != nullptr) {
    for (const Obstacle& o : *around.obstacles) {
      add(o.placement.translation(), o.body.radius_about_z());
    }
  }
  const double pad = 2.0 * low.body.radius_about_z() + 0.5;
  lo -= Vec2::Constant(pad);
  hi += Vec2::Constant(pad);
}

}  // namespace

SpaceTimePlan plan_space_time(const Robot& low, const Surroundings& around,
                              const SpaceTimePlanOptions& options) {
  const Clock::time_point t_begin = Clock::now();
  const auto& names = space_time_planners();
  if (std::find(names.begin(), names.end(), options.planner) == names.end()) {
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    throw InvalidInput("space-time planner: unknown planner '" + options.planner +
                       "' (known: " + list + ")");
  }
  if (!(options.time_limit > 0.0) || !std::isfinite(options.time_limit)) {
    throw InvalidInput("space-time planner: time_limit must be a finite number > 0 s");
  }
  if (!(options.period > 0.0) || !std::isfinite(options.period)) {
    throw InvalidInput("space-time planner: period must be a finite number > 0 s");
  }
  if (!(options.match_tolerance >= 0.0)) {
    throw InvalidInput("space-time planner: match_tolerance must be >= 0");
  }
  silence_ompl();

  SpaceTimePlan out;
  out.planner = options.planner;
  SpaceTimeChecker checker(low, around, options.check);
  // The limits, and the robot's own timing: the plan starts when it starts.
  const VelocityProfile& profile = *low.profile;
  const std::shared_ptr<const Timing> own = low.motion_timing();

  Problem pb;
  pb.checker = &checker;
  pb.vmax = checker.vmax();
  automatic_bounds(low, around, pb.lo, pb.hi);
  if (options.bounds_min) pb.lo = *options.bounds_min;
  if (options.bounds_max) pb.hi = *options.bounds_max;
  const Vec3 start3 = low.path->start(), goal3 = low.path->goal();
  pb.start = {start3.x(), start3.y(), own->start_time()};
  pb.goal = Vec2(goal3.x(), goal3.y());
  auto finish = [&](std::string reason) {
    out.reason = std::move(reason);
    out.compute_time = seconds_since(t_begin);
    return out;
  };
  auto in_bounds = [&](double x, double y) {
    return x >= pb.lo.x() && y >= pb.lo.y() && x <= pb.hi.x() && y <= pb.hi.y();
  };
  if (!in_bounds(pb.start.x, pb.start.y) || !in_bounds(pb.goal.x(), pb.goal.y())) {
    return finish("the start or the goal lies outside the planning bounds");
  }
  if (pb.goal.x() == pb.start.x && pb.goal.y() == pb.start.y) {
    return finish("the path ends where it starts: there is no motion in the plane to plan");
  }
  if (!checker.state_valid(pb.start)) {
    return finish("the start is blocked at the start time");
  }
  out.earliest_arrival =
      pb.start.t + std::hypot(pb.goal.x() - pb.start.x, pb.goal.y() - pb.start.y) / pb.vmax;
  const double goal_free = checker.rest_free_from(pb.goal.x(), pb.goal.y(), options.period);
  if (!std::isfinite(goal_free)) {
    return finish("the goal is never free (an obstacle covers it or a higher robot rests on it)");
  }
  out.earliest_arrival = std::max(out.earliest_arrival, goal_free);
  pb.goal_from = out.earliest_arrival;
  pb.bound = options.time_bound > 0.0
                 ? options.time_bound
                 : std::max(out.earliest_arrival, checker.horizon()) +
                       (own->arrival_time() - own->start_time()) + 1.0;
  out.time_bound = pb.bound;
  if (pb.bound < pb.goal_from) {
    std::ostringstream os;
    os << "the time bound " << pb.bound << " s is earlier than the earliest possible arrival "
       << pb.goal_from << " s";
    return finish(os.str());
  }

  // A solution made executable: shortcut, turned into a collmap path, re-timed along it with the
  // collision map (acceleration limits included) and certified.
  struct Retimed {
    bool found = false;
    std::string reason;
    std::vector<SpaceTimePoint> simplified;
    paths::PathPtr path;
    std::shared_ptr<const Timing> timing;
    double arrival = 0.0;
    Certificate certificate;
  };
  double relative_speed = profile.vmax();
  double high_speed = 0.0;
  for (const Robot* h : around.higher) {
    high_speed = std::max(high_speed, h->motion_timing()->max_speed() *
                                          point_speed_per_length(*h->path, h->heading, h->body));
  }
  relative_speed += high_speed;
  auto retime = [&](const std::vector<SpaceTimePoint>& waypoints) {
    Retimed rt;
    rt.simplified = options.simplify ? shortcut(waypoints, checker) : waypoints;
    // A collmap path through the waypoints' positions.
    std::vector<Vec3> vertices;
    for (const SpaceTimePoint& p : rt.simplified) {
      const Vec3 v(p.x, p.y, start3.z());
      if (vertices.empty() || (v - vertices.back()).norm() > 1e-9) vertices.push_back(v);
    }
    if (vertices.size() < 2) {
      rt.reason = "the solution does not move in the plane";
      return rt;
    }
    paths::PathPtr path = options.spline
                              ? paths::PathPtr(std::make_shared<paths::SplinePath>(vertices))
                              : paths::PathPtr(std::make_shared<paths::PolylinePath>(vertices));
    if (around.workspace) {
      if (auto why = workspace_violation(low, *path, *around.workspace)) {
        rt.reason = "the new path leaves the workspace: " + *why;
        return rt;
      }
    }
    // Re-timed with the collision map along the new path.
    const VelocityProfile moved(path->length(), profile.vmax(), profile.accel(), own->start_time());
    const TimeGrid grid(options.period, std::max(checker.horizon(), options.period));
    const CollisionRegion region = region_among(low, *path, around, grid, options.analysis);
    const MinimalDelay md = minimal_delay(region, moved, options.analysis.max_delay);
    std::shared_ptr<const VelocityProfile> delayed;
    if (md.delay) delayed = std::make_shared<VelocityProfile>(moved.delayed(*md.delay));
    // The speed reduction avoids the region at the servo samples; between them the robots move.
    // When the certificate finds contact there, the timing is made again keeping a margin in s
    // from the region of half, one, two, four periods of the largest relative speed.
    SpeedReduction sr;
    for (int attempt = 0; attempt < 5; ++attempt) {
      SpeedReductionOptions sro;
      if (attempt > 0) sro.margin = relative_speed * options.period * 0.5 * std::ldexp(1.0, attempt - 1);
      const SpeedReduction next =
          reduce_speed(region, moved, attempt == 0 ? delayed.get() : nullptr, sro);
      if (!next.found) {
        if (attempt == 0) {
          rt.reason = "no timing along the new path avoids the region: " + next.reason;
          return rt;
        }
        break;
      }
      sr = next;
      rt.certificate = certify_among(low, paths::Trajectory(path, sr.timing, low.heading), around,
                                     options.period, options.analysis);
      if (rt.certificate.certified) break;
    }
    rt.found = true;
    rt.path = std::move(path);
    rt.timing = sr.timing;
    rt.arrival = sr.arrival_time;
    return rt;
  };
  // Anything replaces a failed re-timing (the latest reason is kept); then certified before
  // uncertified, then the earlier arrival.
  auto better = [](const Retimed& a, const Retimed& b) {
    if (!b.found) return true;
    if (!a.found) return false;
    if (a.certificate.certified != b.certificate.certified) return a.certificate.certified;
    return a.arrival < b.arrival;
  };
  const bool match_retimed = options.match_retimed && options.retime;

  // Planning rounds.
  const Clock::time_point t_plan = Clock::now();
  const double target_hi =
      options.target_arrival ? *options.target_arrival * (1.0 + options.match_tolerance) : -kInf;
  std::vector<SpaceTimePoint> best;
  Retimed best_retimed;  // with match_retimed: the best re-timing of the solutions so far
  const double slice = options.restart_after > 0.0 ? options.restart_after : options.time_limit / 5.0;
  for (std::uint32_t round = 0;; ++round) {
    const double remaining = options.time_limit - seconds_since(t_plan);
    if (remaining <= 0.0) break;
    ++out.rounds;
    std::optional<std::vector<SpaceTimePoint>> sol;
    try {
      sol = plan_round(options.planner, pb, options.seed, round, std::min(remaining, slice),
                       options.range);
    } catch (const ompl::Exception& e) {
      out.planning_time = seconds_since(t_plan);
      return finish(std::string("OMPL failed: ") + e.what());
    }
    if (!sol) continue;  // restart with the same bound (the loop ends when time is up)
    const double arrival = sol->back().t;
    bool matched = options.target_arrival && arrival <= target_hi;
    SpaceTimeSolution found{seconds_since(t_plan), arrival, std::nullopt, std::nullopt};
    if (best.empty() || arrival < best.back().t) {
      best = std::move(*sol);
      if (match_retimed) {
        Retimed rt = retime(best);
        found.retimed_after = seconds_since(t_plan);
        if (rt.found && rt.certificate.certified) found.retimed_arrival = rt.arrival;
        if (better(rt, best_retimed)) best_retimed = std::move(rt);
        matched = options.target_arrival && best_retimed.found &&
                  best_retimed.certificate.certified && best_retimed.arrival <= target_hi;
      }
    } else if (match_retimed) {
      matched = false;  // not re-timed: only an improvement of the raw arrival is
    }
    out.solutions.push_back(found);
    if (!out.time_to_first_solution) out.time_to_first_solution = found.found_after;
    if (matched && !out.time_to_match) {
      out.time_to_match = match_retimed ? *found.retimed_after : found.found_after;
    }
    if (!options.anytime || out.time_to_match) break;
    double next = arrival - std::max(options.period, 0.2 * (arrival - pb.goal_from));
    if (options.target_arrival) next = std::max(next, std::min(target_hi, arrival - options.period));
    if (next < pb.goal_from + 1e-9) break;  // nothing earlier can exist
    pb.bound = next;
  }
  out.planning_time = seconds_since(t_plan);
  if (best.empty()) {
    std::ostringstream os;
    os << options.planner << " found no solution within the time limit of " << options.time_limit
       << " s (time bound " << out.time_bound << " s)";
    return finish(os.str());
  }
  out.raw_found = true;
  out.raw_waypoints = best;
  out.raw_arrival_time = best.back().t;
  if (!options.retime) return finish("not re-timed (retime is off)");
  // With match_retimed every improvement of `best` was re-timed in the loop already.
  Retimed rt = match_retimed ? std::move(best_retimed) : retime(best);
  out.simplified_waypoints = std::move(rt.simplified);
  if (!rt.found) return finish(rt.reason);
  out.certificate = rt.certificate;
  out.path = rt.path;
  out.timing = rt.timing;
  out.arrival_time = rt.arrival;
  out.found = true;
  out.compute_time = seconds_since(t_begin);
  return out;
}

Fallback space_time_fallback(const SpaceTimePlanOptions& base) {
  return [base](const Robot& low, const Surroundings& around, double period, double latest,
                std::string& why) -> std::optional<FallbackMotion> {
    SpaceTimePlanOptions o = base;
    o.period = period;
    o.time_bound = latest;
    if (around.workspace && !o.bounds_min) {
      o.bounds_min = around.workspace->min;
      o.bounds_max = around.workspace->max;
    }
    const SpaceTimePlan plan = plan_space_time(low, around, o);
    if (!plan.found) {
      why = "ompl " + plan.planner + ": " + plan.reason;
      return std::nullopt;
    }
    return FallbackMotion{plan.path, plan.timing, "ompl " + plan.planner};
  };
}

}  // namespace collmap::analysis

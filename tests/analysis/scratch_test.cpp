#include <collmap/analysis/pair_analysis.hpp>
#include <collmap/analysis/disc_region.hpp>
#include <collmap/analysis/time_delay.hpp>
#include <collmap/core/servo_timing.hpp>
#include "support/disc_scenarios.hpp"
#include "support/pair_fixture.hpp"
#include <gtest/gtest.h>
#include <cstdio>
namespace collmap::analysis {
TEST(Scratch, TwoCrossings) {
  for (double d : {1.6, 1.8, 2.0, 2.2}) {
  auto high = test_support::disc_robot("h", 0.3, 1.0, PathSpec::Type::Polyline,
     {Vec3(1.5,-2,0), Vec3(1.5,1.5,0), Vec3(5.6,1.5,0), Vec3(5.6,-2,0)}, 2.0, 2.0, d);
  auto low = test_support::line_robot("l", 0.3, {0,0}, {6,0}, 1.0, 0.5);
  Scenario sc = test_support::make_scenario({high, low}, 0.01);
  auto f = test_support::make_pair_fixture(sc);
  auto region = build_disc_region(f.high, f.high_disc(), *f.robots[1].path, f.low_disc(), f.grid);
  auto md = minimal_delay(region, *f.robots[1].profile, 100);
  std::unique_ptr<VelocityProfile> del;
  if (md.delay) del = std::make_unique<VelocityProfile>(f.robots[1].profile->delayed(*md.delay));
  auto sr = reduce_speed(region, *f.robots[1].profile, del.get());
  auto nd = reduce_speed(region, *f.robots[1].profile, nullptr);
  std::printf("  nodelay found=%d method=%s arr=%g lb=%g reason=%s\n", nd.found, to_string(nd.method), nd.arrival_time, nd.lower_bound, nd.reason.c_str());
  std::printf("d=%g collides=%d md=%g sr found=%d method=%s arr=%g lb=%g delay_arr=%g reason=%s\n", d, static_cast<int>(collides(region,*f.robots[1].profile)),
    md.delay?*md.delay:-1, sr.found, to_string(sr.method), sr.arrival_time, sr.lower_bound, del?del->arrival_time():-1, sr.reason.c_str());
  }
}
TEST(Scratch, Paper) {
  Scenario sc = read_scenario(COLLMAP_DATA_DIR "/scenarios/paper_table1.yaml");
  auto f = test_support::make_pair_fixture(sc);
  auto region = build_disc_region(f.high, f.high_disc(), *f.robots[1].path, f.low_disc(), f.grid);
  auto md = minimal_delay(region, *f.robots[1].profile, 100);
  std::unique_ptr<VelocityProfile> del;
  if (md.delay) del = std::make_unique<VelocityProfile>(f.robots[1].profile->delayed(*md.delay));
  auto sr = reduce_speed(region, *f.robots[1].profile, del.get());
  std::printf("paper md=%g sr found=%d method=%s arr=%g lb=%g delay_arr=%g orig=%g\n", md.delay?*md.delay:-1, sr.found, to_string(sr.method), sr.arrival_time, sr.lower_bound, del?del->arrival_time():-1, f.robots[1].profile->arrival_time());
  auto nodel = reduce_speed(region, *f.robots[1].profile, nullptr);
  std::printf("paper no delay: found=%d method=%s arr=%g lb=%g\n", nodel.found, to_string(nodel.method), nodel.arrival_time, nodel.lower_bound); std::printf("%s\n", nodel.reason.c_str());
}
}
namespace collmap::analysis {
TEST(Scratch, Tie) {
  auto high = test_support::disc_robot("h", 0.3, 1.0, PathSpec::Type::Polyline,
     {Vec3(1.53,-2.1,0), Vec3(1.53,1.47,0), Vec3(5.61,1.47,0), Vec3(5.61,-2.1,0)}, 2.1, 1.9, 1.83);
  auto low = test_support::line_robot("l", 0.3, {0,0}, {6.03,0}, 1.0, 0.5);
  auto f = test_support::make_pair_fixture(test_support::make_scenario({high, low}, 0.01));
  for (long m = 0; m < 200; ++m) {
    const test_support::SampledMotion moved{&f.low_positions, m, Vec2::Zero()};
    auto check = test_support::direct_collision(f.high_positions, f.high_disc(), moved, f.low_disc(), false);
    if (check.min_tie < 1e-6) {
      for (std::size_t k = 0; k < 2000; ++k) {
        double tm = test_support::tie_margin(test_support::at_or_last(f.high_positions, k), f.high_disc(), moved.at(k), f.low_disc());
        if (tm < 1e-9) { auto ph = test_support::at_or_last(f.high_positions, k); auto pl = moved.at(k); std::printf("m=%ld k=%zu tie=%g ph=(%g,%g) pl=(%g,%g) first=%d\n", m, k, tm, ph.x(), ph.y(), pl.x(), pl.y(), check.first?static_cast<int>(*check.first):-1); }
      }
    }
  }
}
}

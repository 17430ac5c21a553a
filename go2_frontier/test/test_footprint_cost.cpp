// The footprint-aware cost grid (issue 15): S2's pinch points (0.725 m beside
// the pillars, 0.625 m beside drum_ns, 0.85 m doors) are plannable with the
// Go2 footprint but dear, D stays the path length in metres, and single-cell
// map changes at a gap's edges change neither reachability nor D much. The
// obstacles are rasterised conservatively (a cell is occupied when any part of
// it touches the obstacle, as an OctoMap projection does), at sub-cell offsets.
#include <go2_frontier/grid_planner.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using go2_frontier::GridPlanner;
using go2_frontier::GridPlannerParams;
using go2_frontier::OccupancyGrid;

namespace {

struct Box {
  Eigen::Vector2d lo, hi;
};
struct Disc {
  Eigen::Vector2d c;
  double r;
};

// 5 x 4 m, free, obstacles shifted by `offset_m` in x and y.
OccupancyGrid raster(const std::vector<Box>& boxes, const std::vector<Disc>& discs,
                     double offset_m) {
  OccupancyGrid map(50, 40, 0.1, Eigen::Vector2d::Zero(), 0);
  const Eigen::Vector2d o(offset_m, offset_m);
  const double h = 0.05;
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      const Eigen::Vector2d p = map.cellCenter(x, y);
      bool occ = false;
      for (const Box& b : boxes) {
        const Eigen::Vector2d lo = b.lo + o;
        const Eigen::Vector2d hi = b.hi + o;
        occ = occ || (p.x() + h > lo.x() && p.x() - h < hi.x() && p.y() + h > lo.y() &&
                      p.y() - h < hi.y());
      }
      for (const Disc& d : discs) {
        const Eigen::Vector2d c = d.c + o;
        const Eigen::Vector2d q(std::clamp(c.x(), p.x() - h, p.x() + h),
                                std::clamp(c.y(), p.y() - h, p.y() + h));
        occ = occ || (q - c).norm() < d.r;
      }
      if (occ) {
        map.at(x, y) = 100;
      }
    }
  }
  return map;
}

// A wall (x in [2.4, 2.55]) across the room with one opening of free width
// `gap_m` centred at y = 2 (a door) -- or, with `post_r_m` > 0, a wider opening
// with a post of that radius in its middle leaving two gaps of `gap_m`.
OccupancyGrid pinch(double gap_m, double post_r_m, double offset_m) {
  const double half = post_r_m > 0.0 ? post_r_m + gap_m : 0.5 * gap_m;
  std::vector<Box> boxes = {{{2.4, 0.0}, {2.55, 2.0 - half}}, {{2.4, 2.0 + half}, {2.55, 4.0}}};
  std::vector<Disc> discs;
  if (post_r_m > 0.0) {
    discs.push_back({{2.475, 2.0}, post_r_m});
  }
  return raster(boxes, discs, offset_m);
}

struct Passage {
  bool reachable = false;
  double length_m = 0.0;
  double cost_m = 0.0;
};

Passage pass(const OccupancyGrid& map, const GridPlannerParams& p) {
  GridPlanner planner(p);
  planner.setMap(map);
  Passage out;
  if (!planner.computeDistancesFrom({1.0, 1.6})) {
    return out;
  }
  int gx = 0;
  int gy = 0;
  map.worldToCell({4.0, 1.6}, gx, gy);
  const int goal = map.index(gx, gy);
  out.length_m = planner.distance_m(goal);
  out.cost_m = planner.cost_m(goal);
  out.reachable = std::isfinite(out.length_m);
  return out;
}

struct S2Pinch {
  const char* name;
  double gap_m;
  double post_r_m;
};
const S2Pinch kPinches[] = {
    {"beside pillar_w / pillar_e (0.725 m)", 0.725, 0.2},
    {"beside drum_ns (0.625 m)", 0.625, 0.3},
    {"a 1 m door (0.85 m)", 0.85, 0.0},
};
const double kOffsets[] = {0.0, 0.025, 0.05, 0.075};

}  // namespace

TEST(FootprintCost, S2PinchPointsArePlannableButDear) {
  const GridPlannerParams go2;  // the defaults are the Go2 footprint
  for (const S2Pinch& pinch_point : kPinches) {
    for (double off : kOffsets) {
      const OccupancyGrid map = pinch(pinch_point.gap_m, pinch_point.post_r_m, off);
      const Passage p = pass(map, go2);
      ASSERT_TRUE(p.reachable) << pinch_point.name << ", offset " << off;
      // D is metres of path: at least the straight line 3 m, at most a modest detour.
      EXPECT_GE(p.length_m, 3.0 - 1e-9) << pinch_point.name;
      EXPECT_LT(p.length_m, 4.5) << pinch_point.name;
      // Dear: its cost exceeds its length (the premium) clearly, and by more than
      // twice the premium through a wide (1.6 m) door.
      const Passage wide = pass(pinch(1.6, 0.0, off), go2);
      ASSERT_TRUE(wide.reachable);
      EXPECT_GT(p.cost_m - p.length_m, 0.1) << pinch_point.name;
      EXPECT_GT(p.cost_m - p.length_m, 2.0 * (wide.cost_m - wide.length_m)) << pinch_point.name;
    }
  }
}

TEST(FootprintCost, TheOldBinaryClearanceClosedTheDrumGap) {
  // What the issue measured: clearance > 0.3 m on the 0.1 m grid, no cost.
  GridPlannerParams old;
  old.robot_radius_m = 0.3;
  old.circumscribed_radius_m = 0.3;
  old.inflation_radius_m = 0.3;
  old.inflation_cost_weight = 0.0;
  int closed = 0;
  for (double off : kOffsets) {
    closed += pass(pinch(0.625, 0.3, off), old).reachable ? 0 : 1;
  }
  EXPECT_EQ(closed, 4);
}

TEST(FootprintCost, SingleCellChangesAtTheGapEdgesKeepReachabilityAndD) {
  const GridPlannerParams go2;
  for (const S2Pinch& pinch_point : kPinches) {
    for (double off : kOffsets) {
      const OccupancyGrid base = pinch(pinch_point.gap_m, pinch_point.post_r_m, off);
      const Passage ref = pass(base, go2);
      ASSERT_TRUE(ref.reachable);
      // Every free cell 4-adjacent to an obstacle cell in the wall's column band
      // (the gap's edges) becomes occupied, one at a time.
      int changes = 0;
      for (int y = 1; y + 1 < base.height(); ++y) {
        for (int x = 22; x <= 27; ++x) {
          if (base.at(x, y) != 0) {
            continue;
          }
          const bool edge = base.at(x - 1, y) == 100 || base.at(x + 1, y) == 100 ||
                            base.at(x, y - 1) == 100 || base.at(x, y + 1) == 100;
          if (!edge) {
            continue;
          }
          OccupancyGrid changed = base;
          changed.at(x, y) = 100;
          const Passage p = pass(changed, go2);
          ++changes;
          ASSERT_TRUE(p.reachable)
              << pinch_point.name << " closed by cell (" << x << ", " << y << "), offset " << off;
          EXPECT_NEAR(p.length_m, ref.length_m, 0.25) << pinch_point.name;
        }
      }
      EXPECT_GT(changes, 4);
    }
  }
}

TEST(FootprintCost, DIsLengthNotCostAndAStarAgrees) {
  const OccupancyGrid map = pinch(0.725, 0.2, 0.0);
  GridPlannerParams same;
  same.path_inflation_cost_weight = same.inflation_cost_weight;  // A* on the scoring's cost
  GridPlanner planner{same};
  planner.setMap(map);
  ASSERT_TRUE(planner.computeDistancesFrom({1.05, 1.65}));  // a cell centre: no start offset
  int gx = 0;
  int gy = 0;
  map.worldToCell({4.0, 1.6}, gx, gy);
  const int goal = map.index(gx, gy);
  double len = 0.0;
  double cost = 0.0;
  const std::vector<int> path = planner.planAStar(planner.startCell(), goal, &len, &cost);
  ASSERT_FALSE(path.empty());
  EXPECT_NEAR(planner.pathLength_m(path), len, 1e-9);
  EXPECT_NEAR(cost, planner.cost_m(goal), 1e-6);  // A* and Dijkstra: the same optimum
  EXPECT_NEAR(len, planner.distance_m(goal), 1e-6);
  EXPECT_GT(cost, len);
  // Through the middle of a gap: every path cell keeps clear of the lethal radius.
  for (int c : path) {
    EXPECT_GT(planner.distanceField().distance_m(c), GridPlannerParams().robot_radius_m);
    EXPECT_GE(planner.costFactor(c), 1.0);
  }
}

TEST(FootprintCost, RejectsInconsistentRadii) {
  GridPlannerParams p;
  p.circumscribed_radius_m = 0.1;  // < robot_radius_m
  EXPECT_THROW(GridPlanner{p}, std::invalid_argument);
  p = GridPlannerParams();
  p.inflation_radius_m = 0.2;  // < circumscribed
  EXPECT_THROW(GridPlanner{p}, std::invalid_argument);
  p = GridPlannerParams();
  p.inflation_cost_weight = -1.0;
  EXPECT_THROW(GridPlanner{p}, std::invalid_argument);
}

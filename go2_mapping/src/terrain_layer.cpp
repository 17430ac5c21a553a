#include "go2_mapping/terrain_layer.h"

#include <algorithm>
#include <cmath>

namespace go2_mapping {
namespace {

double ramp(double v, double free_v, double max_v) {
  return std::clamp((v - free_v) / (max_v - free_v), 0.0, 1.0);
}

}  // namespace

TerrainTerms TerrainLayer::terms(const MapProjection& p, int x, int y) const {
  TerrainTerms t;
  const ColumnMasks centre = p.masks(x, y);
  if (p.projectedOf(centre) == 100) {
    t.known = true;
    t.difficulty = 100;
    return t;
  }
  const int centre_bit = p.groundBitOf(centre);
  if (centre_bit < 0)
    return t;
  t.known = true;
  const double res = p.resolution();
  const double gc = p.bitTopZ(centre_bit);
  // One column lookup per neighbour: ground height and obstacle status from its masks.
  double g[5][5];
  bool ok[5][5];
  for (int dy = -kRadius; dy <= kRadius; ++dy) {
    for (int dx = -kRadius; dx <= kRadius; ++dx) {
      const ColumnMasks m = p.masks(x + dx, y + dy);
      const int b = p.groundBitOf(m);
      const bool k = b >= 0 && p.projectedOf(m) != 100;
      ok[dy + kRadius][dx + kRadius] = k;
      g[dy + kRadius][dx + kRadius] = k ? p.bitTopZ(b) : 0.0;
    }
  }
  // Step and roughness over the 3x3 neighbourhood.
  double sum = 0, sum2 = 0;
  int n3 = 0;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      if (!ok[dy + kRadius][dx + kRadius])
        continue;
      const double v = g[dy + kRadius][dx + kRadius];
      t.step_m = std::max(t.step_m, std::abs(v - gc));
      sum += v;
      sum2 += v * v;
      ++n3;
    }
  }
  if (n3 >= 3) {
    const double mean = sum / n3;
    t.rough_m = std::sqrt(std::max(0.0, sum2 / n3 - mean * mean));
  }
  // Least-squares plane g = a + b x + c y over the 5x5 neighbourhood.
  double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0, sg = 0, sxg = 0, syg = 0;
  int n5 = 0;
  for (int dy = -kRadius; dy <= kRadius; ++dy) {
    for (int dx = -kRadius; dx <= kRadius; ++dx) {
      if (!ok[dy + kRadius][dx + kRadius])
        continue;
      const double xm = dx * res, ym = dy * res, v = g[dy + kRadius][dx + kRadius];
      sx += xm;
      sy += ym;
      sxx += xm * xm;
      syy += ym * ym;
      sxy += xm * ym;
      sg += v;
      sxg += xm * v;
      syg += ym * v;
      ++n5;
    }
  }
  if (n5 >= 6) {
    // Centre the sums, then solve the 2x2 system for the gradient (b, c).
    const double cxx = sxx - sx * sx / n5, cyy = syy - sy * sy / n5, cxy = sxy - sx * sy / n5;
    const double cxg = sxg - sx * sg / n5, cyg = syg - sy * sg / n5;
    const double det = cxx * cyy - cxy * cxy;
    if (det > 1e-12) {
      const double b = (cxg * cyy - cyg * cxy) / det;
      const double c = (cyg * cxx - cxg * cxy) / det;
      t.slope_deg = std::atan(std::hypot(b, c)) * 180.0 / M_PI;
    }
  }
  const double score = std::max({ramp(t.step_m, config_.step_free_m, config_.step_max_m),
                                 ramp(t.rough_m, config_.rough_free_m, config_.rough_max_m),
                                 ramp(t.slope_deg, config_.slope_free_deg, config_.slope_max_deg)});
  t.difficulty = int(std::lround(100.0 * score));
  return t;
}

CellBox TerrainLayer::update(const MapProjection& projection,
                             const std::vector<CellXY>& changed_columns) {
  CellBox box;
  ++batch_;
  for (const CellXY& c : changed_columns) {
    for (int dy = -kRadius; dy <= kRadius; ++dy) {
      for (int dx = -kRadius; dx <= kRadius; ++dx) {
        const int x = c.x + dx, y = c.y + dy;
        uint32_t& s = stamps_.at(x, y);
        if (s == batch_)
          continue;
        s = batch_;
        values_.at(x, y) = int8_t(terms(projection, x, y).difficulty);
        box.add(x, y);
      }
    }
  }
  return box;
}

void TerrainLayer::recompute(const MapProjection& projection, const CellBox& box) {
  if (box.empty())
    return;
  values_.reserve(box);
  for (int y = box.min_y; y <= box.max_y; ++y) {
    for (int x = box.min_x; x <= box.max_x; ++x) {
      values_.ref(x, y) = int8_t(terms(projection, x, y).difficulty);
    }
  }
}

}  // namespace go2_mapping

// thesis §4.5.2 — run-length segmentation into connected colour regions; see segmenter.hpp.
#include "behaviors/vision/segmenter.hpp"

#include <algorithm>

namespace osm::vision {

Segmenter::Segmenter(const ColorModel& colors, int min_area)
    : colors_(colors), min_area_(min_area) {}

int Segmenter::find(int i) {
  while (runs_[static_cast<std::size_t>(i)].parent != i) {
    Run& r = runs_[static_cast<std::size_t>(i)];
    r.parent = runs_[static_cast<std::size_t>(r.parent)].parent;  // path halving
    i = r.parent;
  }
  return i;
}

const std::vector<Region>& Segmenter::segment(const hal::Frame& frame) {
  width_ = frame.width;
  height_ = frame.height;
  runs_.clear();
  row_.resize(static_cast<std::size_t>(width_));
  row_start_.assign(static_cast<std::size_t>(height_) + 1, 0);
  width_of_row_.resize(static_cast<std::size_t>(height_));
  widest_above_.resize(static_cast<std::size_t>(height_));
  lit_above_.resize(static_cast<std::size_t>(height_));
  encode_runs(frame);
  gather(label_regions());
  return regions_;
}

// Classify and run-length encode, joining each run to the runs above it that it touches.
void Segmenter::encode_runs(const hal::Frame& frame) {
  for (int y = 0; y < height_; ++y) {
    row_start_[static_cast<std::size_t>(y)] = static_cast<int>(runs_.size());
    const std::uint8_t* px = frame.rgb.data() + static_cast<std::size_t>(y) * width_ * 3;
    for (int x = 0; x < width_; ++x) {
      row_[static_cast<std::size_t>(x)] = colors_.surface(px[x * 3], px[x * 3 + 1], px[x * 3 + 2]);
    }
    for (int x = 0; x < width_;) {
      const std::uint8_t c = row_[static_cast<std::size_t>(x)];
      if (!colors_.is_object(c & ~ColorModel::kShaded)) {
        ++x;
        continue;
      }
      Run run{y, x, x, c, static_cast<int>(runs_.size()), 0, 0, 0};
      for (; x < width_ && row_[static_cast<std::size_t>(x)] == c; ++x) {
        run.r += px[x * 3];
        run.g += px[x * 3 + 1];
        run.b += px[x * 3 + 2];
        run.x1 = x;
      }
      runs_.push_back(run);
    }
    if (y == 0) continue;
    const int above0 = row_start_[static_cast<std::size_t>(y - 1)];
    const int here0 = row_start_[static_cast<std::size_t>(y)];
    const int here1 = static_cast<int>(runs_.size());
    int a = above0;
    for (int h = here0; h < here1; ++h) {
      const Run& cur = runs_[static_cast<std::size_t>(h)];
      while (a < here0 && runs_[static_cast<std::size_t>(a)].x1 < cur.x0) ++a;
      for (int k = a; k < here0 && runs_[static_cast<std::size_t>(k)].x0 <= cur.x1; ++k) {
        const std::uint8_t above = runs_[static_cast<std::size_t>(k)].color;
        if (((above ^ cur.color) & ~ColorModel::kShaded) != 0) continue;  // another colour
        if ((above & ColorModel::kShaded) && !(cur.color & ColorModel::kShaded)) continue;
        const int ra = find(k), rb = find(h);
        if (ra != rb) runs_[static_cast<std::size_t>(std::max(ra, rb))].parent = std::min(ra, rb);
      }
    }
  }
  row_start_[static_cast<std::size_t>(height_)] = static_cast<int>(runs_.size());
}

// Each run's region: its root's, then split where two objects' tops meet at a waist. The number
// of regions.
int Segmenter::label_regions() {
  region_of_.assign(runs_.size(), -1);
  run_region_.assign(runs_.size(), -1);
  int regions = 0;
  rows_.clear();  // each region's first and last row
  for (std::size_t i = 0; i < runs_.size(); ++i) {
    int& slot = region_of_[static_cast<std::size_t>(find(static_cast<int>(i)))];
    if (slot < 0) {
      slot = regions++;
      rows_.emplace_back(runs_[i].y, runs_[i].y);
    }
    run_region_[i] = slot;
    rows_[static_cast<std::size_t>(slot)].second = runs_[i].y;
  }
  const int joined = regions;
  for (int slot = 0; slot < joined; ++slot) regions += split_at_waist(slot, regions);
  return regions;
}

// Gather each region's statistics; runs are in raster order, so the first run of a region is its
// first pixel. The regions large enough, in the order of their first pixels.
void Segmenter::gather(int regions) {
  all_.assign(static_cast<std::size_t>(regions), Region{});
  first_run_.assign(static_cast<std::size_t>(regions), -1);
  for (std::size_t i = 0; i < runs_.size(); ++i) {
    const int slot = run_region_[i];
    const Run& run = runs_[i];
    Region& reg = all_[static_cast<std::size_t>(slot)];
    if (first_run_[static_cast<std::size_t>(slot)] < 0) {
      first_run_[static_cast<std::size_t>(slot)] = static_cast<int>(i);
      reg.color = static_cast<std::uint8_t>(run.color & ~ColorModel::kShaded);
      reg.x0 = run.x0;
      reg.y0 = run.y;
      reg.x1 = run.x1;
      reg.label = slot;
    }
    const int n = run.x1 - run.x0 + 1;
    reg.area += n;
    reg.cx += (run.x0 + run.x1) * 0.5 * n;
    reg.cy += static_cast<double>(run.y) * n;
    reg.x0 = std::min(reg.x0, run.x0);
    reg.x1 = std::max(reg.x1, run.x1);
    reg.y1 = run.y;
    reg.r += run.r;
    reg.g += run.g;
    reg.b += run.b;
    if (!(run.color & ColorModel::kShaded)) {
      reg.top_area += n;
      reg.tcx += (run.x0 + run.x1) * 0.5 * n;
      reg.tcy += static_cast<double>(run.y) * n;
    }
  }
  regions_.clear();
  for (Region& reg : all_) {
    const double n = reg.area;
    reg.cx /= n;
    reg.cy /= n;
    reg.r /= n;
    reg.g /= n;
    reg.b /= n;
    if (reg.top_area > 0) {
      reg.tcx /= reg.top_area;
      reg.tcy /= reg.top_area;
    }
    if (reg.area >= min_area_) regions_.push_back(reg);
  }
  std::sort(regions_.begin(), regions_.end(), [&](const Region& a, const Region& b) {
    return first_run_[static_cast<std::size_t>(a.label)] <
           first_run_[static_cast<std::size_t>(b.label)];
  });
}

int Segmenter::split_at_waist(int slot, int next) {
  const auto [y0, y1] = rows_[static_cast<std::size_t>(slot)];
  if (y1 - y0 < 4) return 0;
  // The region's lit width in each row, the widest row above each row, and the lit area above it.
  for (int y = y0; y <= y1; ++y) {
    int w = 0;
    for (int i = row_start_[static_cast<std::size_t>(y)];
         i < row_start_[static_cast<std::size_t>(y) + 1]; ++i) {
      const Run& run = runs_[static_cast<std::size_t>(i)];
      if (run_region_[static_cast<std::size_t>(i)] == slot && !(run.color & ColorModel::kShaded))
        w += run.x1 - run.x0 + 1;
    }
    width_of_row_[static_cast<std::size_t>(y)] = w;
    widest_above_[static_cast<std::size_t>(y)] =
        y == y0 ? w : std::max(w, widest_above_[static_cast<std::size_t>(y - 1)]);
    lit_above_[static_cast<std::size_t>(y)] =
        w + (y == y0 ? 0 : lit_above_[static_cast<std::size_t>(y - 1)]);
  }
  int waist = -1, widest_below = 0;
  double narrowest = kWaist;
  for (int y = y1 - 1; y > y0; --y) {
    widest_below = std::max(widest_below, width_of_row_[static_cast<std::size_t>(y + 1)]);
    const int sides = std::min(widest_below, widest_above_[static_cast<std::size_t>(y - 1)]);
    const int above = lit_above_[static_cast<std::size_t>(y)];
    const int below = lit_above_[static_cast<std::size_t>(y1)] - above;
    const double ratio = width_of_row_[static_cast<std::size_t>(y)] / double(std::max(sides, 1));
    if (sides >= kWaistSides && above >= min_area_ && below >= min_area_ && ratio <= narrowest) {
      narrowest = ratio;
      waist = y;
    }
  }
  if (waist < 0) return 0;
  for (int i = row_start_[static_cast<std::size_t>(waist) + 1];
       i < row_start_[static_cast<std::size_t>(y1) + 1]; ++i) {
    if (run_region_[static_cast<std::size_t>(i)] == slot)
      run_region_[static_cast<std::size_t>(i)] = next;
  }
  return 1;
}

int Segmenter::run_at(int x, int y) const {
  if (y < 0 || y >= height_ || x < 0 || x >= width_) return -1;
  // A row's runs are in order along it: the last one starting at or before x.
  const auto first = runs_.begin() + row_start_[static_cast<std::size_t>(y)];
  const auto last = runs_.begin() + row_start_[static_cast<std::size_t>(y) + 1];
  const auto after = std::upper_bound(first, last, x, [](int v, const Run& r) { return v < r.x0; });
  if (after == first || (after - 1)->x1 < x) return -1;
  return static_cast<int>(after - 1 - runs_.begin());
}

bool Segmenter::contains(const Region& region, int x, int y) const {
  const int i = run_at(x, y);
  return i >= 0 && run_region_[static_cast<std::size_t>(i)] == region.label;
}

bool Segmenter::lit(const Region& region, int x, int y) const {
  const int i = run_at(x, y);
  return i >= 0 && run_region_[static_cast<std::size_t>(i)] == region.label &&
         !(runs_[static_cast<std::size_t>(i)].color & ColorModel::kShaded);
}

std::uint8_t Segmenter::surface_at(int x, int y) const {
  const int i = run_at(x, y);
  return i < 0 ? ColorModel::kNone : runs_[static_cast<std::size_t>(i)].color;
}

const Region* Segmenter::region_at(int x, int y) const {
  const int i = run_at(x, y);
  return i < 0 ? nullptr
               : &all_[static_cast<std::size_t>(run_region_[static_cast<std::size_t>(i)])];
}

template <typename Inside>
std::vector<std::pair<int, int>> Segmenter::edge_of(const Region& region, Inside inside) const {
  std::vector<std::pair<int, int>> out;
  for (int y = region.y0; y <= region.y1; ++y) {
    for (int i = row_start_[static_cast<std::size_t>(y)];
         i < row_start_[static_cast<std::size_t>(y) + 1]; ++i) {
      if (run_region_[static_cast<std::size_t>(i)] != region.label) continue;
      const Run& run = runs_[static_cast<std::size_t>(i)];
      for (int x = run.x0; x <= run.x1; ++x) {
        if (!inside(x, y)) continue;
        const bool edge =
            !inside(x - 1, y) || !inside(x + 1, y) || !inside(x, y - 1) || !inside(x, y + 1);
        if (edge) out.emplace_back(x, y);
      }
    }
  }
  return out;
}

std::vector<std::pair<int, int>> Segmenter::boundary(const Region& region) const {
  return edge_of(region, [&](int x, int y) { return contains(region, x, y); });
}

std::vector<std::pair<int, int>> Segmenter::top_boundary(const Region& region) const {
  return edge_of(region, [&](int x, int y) { return lit(region, x, y); });
}

}  // namespace osm::vision

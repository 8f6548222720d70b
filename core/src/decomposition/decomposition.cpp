#include "cipher/decomposition/decomposition.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <stdexcept>
#include <utility>

namespace cipher {
namespace {

/// A guard against a cell size that would exhaust memory, far above any sensible grid.
constexpr double kMaxCoarseCells = 1e7;

bool finite(const Eigen::Vector2d& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y());
}

/// Area of the union of boxes (all already clipped to one cell): sweep the x slabs between
/// consecutive box edges and merge the y intervals of the boxes spanning each slab.
double unionArea(const std::vector<Eigen::AlignedBox2d>& boxes) {
  std::vector<double> xs;
  xs.reserve(2 * boxes.size());
  for (const auto& b : boxes) {
    xs.push_back(b.min().x());
    xs.push_back(b.max().x());
  }
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());

  double area = 0.0;
  std::vector<std::pair<double, double>> spans;
  for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
    const double x0 = xs[i];
    const double x1 = xs[i + 1];
    spans.clear();
    for (const auto& b : boxes) {
      if (b.min().x() <= x0 && b.max().x() >= x1) spans.emplace_back(b.min().y(), b.max().y());
    }
    if (spans.empty()) continue;
    std::sort(spans.begin(), spans.end());
    double covered = 0.0;
    double lo = spans.front().first;
    double hi = spans.front().second;
    for (const auto& [s0, s1] : spans) {
      if (s0 > hi) {
        covered += hi - lo;
        lo = s0;
        hi = s1;
      } else {
        hi = std::max(hi, s1);
      }
    }
    covered += hi - lo;
    area += covered * (x1 - x0);
  }
  return area;
}

/// Positive-area intersection of a cell with an obstacle, if any.
bool clip(const Eigen::AlignedBox2d& cell, const Box& box, Eigen::AlignedBox2d& out) {
  const Eigen::Vector2d lo = cell.min().cwiseMax(box.lower());
  const Eigen::Vector2d hi = cell.max().cwiseMin(box.upper());
  if (!(hi.x() > lo.x() && hi.y() > lo.y())) return false;
  out = Eigen::AlignedBox2d(lo, hi);
  return true;
}

/// Split points lo = s[0] < ... < s[n] = hi; the ends are copied exactly so that children share
/// their outer edges bit for bit with their parent's neighbours.
std::vector<double> splits(double lo, double hi, int n) {
  std::vector<double> s(static_cast<std::size_t>(n) + 1);
  for (int k = 0; k <= n; ++k) s[static_cast<std::size_t>(k)] = lo + (hi - lo) * k / n;
  s.front() = lo;
  s.back() = hi;
  return s;
}

/// floor(t) clamped to [0, n - 1], clamping before the conversion so huge values stay defined.
int gridIndex(double t, int n) {
  return static_cast<int>(std::clamp(std::floor(t), 0.0, static_cast<double>(n - 1)));
}

const std::vector<int>& emptyList() {
  static const std::vector<int> empty;
  return empty;
}

}  // namespace

Decomposition::Decomposition(const Workspace& ws, double cellSize, double blockedThreshold,
                             double minCellSize)
    : workspace_(ws),
      cellSize_(cellSize),
      blockedThreshold_(blockedThreshold),
      minCellSize_(minCellSize),
      tolerance_(1e-9 * cellSize) {
  if (!finite(ws.min) || !finite(ws.max) || !(ws.max.x() > ws.min.x()) || !(ws.max.y() > ws.min.y())) {
    throw std::invalid_argument("decomposition: the workspace must be a finite non-empty rectangle");
  }
  if (!std::isfinite(cellSize) || cellSize <= 0.0) {
    throw std::invalid_argument("decomposition: cellSize must be positive");
  }
  if (!(blockedThreshold >= 0.0 && blockedThreshold <= 1.0)) {
    throw std::invalid_argument("decomposition: blockedThreshold must lie in [0, 1]");
  }
  if (!std::isfinite(minCellSize) || minCellSize < 0.0) {
    throw std::invalid_argument("decomposition: minCellSize must be >= 0");
  }

  const Eigen::Vector2d extent = ws.max - ws.min;
  // The tolerance keeps an exact multiple from growing a sliver column through rounding.
  const double colsExact = std::max(1.0, std::ceil(extent.x() / cellSize - 1e-9));
  const double rowsExact = std::max(1.0, std::ceil(extent.y() / cellSize - 1e-9));
  if (colsExact * rowsExact > kMaxCoarseCells) {
    throw std::invalid_argument("decomposition: cellSize is too small for the workspace");
  }
  cols_ = static_cast<int>(colsExact);
  rows_ = static_cast<int>(rowsExact);
  const auto count = static_cast<std::size_t>(rows_) * static_cast<std::size_t>(cols_);
  cells_.reserve(count);
  obstaclesByCoarse_.resize(count);
  touching_.resize(count);
  neighbours_.resize(count);

  for (int r = 0; r < rows_; ++r) {
    const double y0 = ws.min.y() + r * cellSize;
    const double y1 = r == rows_ - 1 ? ws.max.y() : ws.min.y() + (r + 1) * cellSize;
    for (int c = 0; c < cols_; ++c) {
      const double x0 = ws.min.x() + c * cellSize;
      const double x1 = c == cols_ - 1 ? ws.max.x() : ws.min.x() + (c + 1) * cellSize;
      Cell cell;
      cell.id = r * cols_ + c;
      cell.coarse = cell.id;
      cell.bounds = Eigen::AlignedBox2d(Eigen::Vector2d(x0, y0), Eigen::Vector2d(x1, y1));
      cell.side = cellSize;
      cells_.push_back(std::move(cell));
    }
  }

  // Bin obstacles by the coarse cells they overlap with positive area.
  for (std::size_t o = 0; o < ws.obstacles.size(); ++o) {
    const Box& box = ws.obstacles[o];
    if (!finite(box.center) || !finite(box.size)) continue;
    const Eigen::Vector2d lo = (box.lower() - ws.min) / cellSize;
    const Eigen::Vector2d hi = (box.upper() - ws.min) / cellSize;
    // One cell of slack either way absorbs rounding; clip() below decides exactly.
    const int c0 = gridIndex(lo.x() - 1.0, cols_);
    const int c1 = gridIndex(hi.x() + 1.0, cols_);
    const int r0 = gridIndex(lo.y() - 1.0, rows_);
    const int r1 = gridIndex(hi.y() + 1.0, rows_);
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) {
        const int id = r * cols_ + c;
        Eigen::AlignedBox2d part;
        if (clip(cells_[static_cast<std::size_t>(id)].bounds, box, part)) {
          obstaclesByCoarse_[static_cast<std::size_t>(id)].push_back(static_cast<int>(o));
        }
      }
    }
  }

  for (auto& cell : cells_) {
    const double area = cell.bounds.volume();
    cell.obstacleFraction = std::clamp(coveredArea(cell.bounds, cell.coarse) / area, 0.0, 1.0);
    cell.blocked = cell.obstacleFraction > blockedThreshold_;
  }
  leafCount_ = static_cast<int>(count);

  for (int r = 0; r < rows_; ++r) {
    for (int c = 0; c < cols_; ++c) {
      const int id = r * cols_ + c;
      if (c + 1 < cols_) link(id, id + 1);
      if (r + 1 < rows_) link(id, id + cols_);
    }
  }
  for (int id = 0; id < static_cast<int>(count); ++id) rebuildNeighbours(id);
}

double Decomposition::coveredArea(const Eigen::AlignedBox2d& bounds, int coarse) const {
  std::vector<Eigen::AlignedBox2d> parts;
  for (int o : obstaclesByCoarse_[static_cast<std::size_t>(coarse)]) {
    Eigen::AlignedBox2d part;
    if (clip(bounds, workspace_.obstacles[static_cast<std::size_t>(o)], part)) parts.push_back(part);
  }
  return parts.empty() ? 0.0 : unionArea(parts);
}

void Decomposition::link(int a, int b) {
  touching_[static_cast<std::size_t>(a)].push_back(b);
  touching_[static_cast<std::size_t>(b)].push_back(a);
}

void Decomposition::rebuildNeighbours(int leaf) {
  auto& touching = touching_[static_cast<std::size_t>(leaf)];
  std::sort(touching.begin(), touching.end());
  auto& out = neighbours_[static_cast<std::size_t>(leaf)];
  out.clear();
  if (cell(leaf).blocked || !cell(leaf).isLeaf()) return;
  for (int n : touching) {
    if (!cell(n).blocked) out.push_back(n);
  }
}

bool Decomposition::sharesSide(int a, int b) const {
  const auto& p = cell(a).bounds;
  const auto& q = cell(b).bounds;
  const double xOverlap = std::min(p.max().x(), q.max().x()) - std::max(p.min().x(), q.min().x());
  const double yOverlap = std::min(p.max().y(), q.max().y()) - std::max(p.min().y(), q.min().y());
  const bool touchX =
      std::abs(p.max().x() - q.min().x()) <= tolerance_ || std::abs(q.max().x() - p.min().x()) <= tolerance_;
  const bool touchY =
      std::abs(p.max().y() - q.min().y()) <= tolerance_ || std::abs(q.max().y() - p.min().y()) <= tolerance_;
  return (touchX && yOverlap > tolerance_) || (touchY && xOverlap > tolerance_);
}

std::vector<int> Decomposition::leaves() const {
  std::vector<int> out;
  out.reserve(static_cast<std::size_t>(leafCount_));
  for (const auto& c : cells_) {
    if (c.isLeaf()) out.push_back(c.id);
  }
  return out;
}

std::vector<int> Decomposition::descendantLeaves(int id) const {
  std::vector<int> out;
  if (!isValid(id)) return out;
  std::vector<int> stack{id};
  while (!stack.empty()) {
    const int top = stack.back();
    stack.pop_back();
    const Cell& c = cell(top);
    if (c.isLeaf()) {
      out.push_back(top);
    } else {
      stack.insert(stack.end(), c.children.begin(), c.children.end());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

int Decomposition::coarseCell(int row, int col) const {
  if (row < 0 || row >= rows_ || col < 0 || col >= cols_) return -1;
  return row * cols_ + col;
}

int Decomposition::cellAt(const Eigen::Vector2d& p) const {
  if (!finite(p) || !workspace_.contains(p)) return -1;
  const Eigen::Vector2d rel = (p - workspace_.min) / cellSize_;
  int col = gridIndex(rel.x(), cols_);
  int row = gridIndex(rel.y(), rows_);
  // Settle rounding against the stored bounds, so cellAt agrees with cell(id).bounds exactly.
  while (col > 0 && p.x() < cell(col).bounds.min().x()) --col;
  while (col + 1 < cols_ && p.x() >= cell(col + 1).bounds.min().x()) ++col;
  while (row > 0 && p.y() < cell(row * cols_).bounds.min().y()) --row;
  while (row + 1 < rows_ && p.y() >= cell((row + 1) * cols_).bounds.min().y()) ++row;

  int id = row * cols_ + col;
  while (!cell(id).isLeaf()) {
    const Cell& c = cell(id);
    const int f = c.factor;
    int i = 0;
    while (i + 1 < f && p.x() >= cell(c.children[static_cast<std::size_t>(i + 1)]).bounds.min().x()) ++i;
    int j = 0;
    while (j + 1 < f && p.y() >= cell(c.children[static_cast<std::size_t>((j + 1) * f)]).bounds.min().y()) {
      ++j;
    }
    id = c.children[static_cast<std::size_t>(j * f + i)];
  }
  return id;
}

const std::vector<int>& Decomposition::neighbours(int leaf) const {
  if (!isValid(leaf)) return emptyList();
  return neighbours_[static_cast<std::size_t>(leaf)];
}

double Decomposition::maxNeighbourDistance() const {
  double best = 0.0;
  for (int a = 0; a < cellCount(); ++a) {
    for (int b : neighbours_[static_cast<std::size_t>(a)]) {
      if (b > a) best = std::max(best, centreDistance(a, b));
    }
  }
  return best;
}

std::vector<int> Decomposition::refine(int leaf, int factor) {
  if (!isValid(leaf) || !cell(leaf).isLeaf() || factor < 2) return {};
  const double childSide = cell(leaf).side / factor;
  if (childSide < minCellSize_ - tolerance_) return {};

  // Copy what we need: pushing children may reallocate cells_.
  const Eigen::AlignedBox2d bounds = cell(leaf).bounds;
  const int level = cell(leaf).level + 1;
  const int coarse = cell(leaf).coarse;
  const std::vector<double> xs = splits(bounds.min().x(), bounds.max().x(), factor);
  const std::vector<double> ys = splits(bounds.min().y(), bounds.max().y(), factor);

  std::vector<int> children;
  children.reserve(static_cast<std::size_t>(factor * factor));
  for (int j = 0; j < factor; ++j) {
    for (int i = 0; i < factor; ++i) {
      Cell child;
      child.id = cellCount();
      child.level = level;
      child.parent = leaf;
      child.coarse = coarse;
      child.bounds = Eigen::AlignedBox2d(
          Eigen::Vector2d(xs[static_cast<std::size_t>(i)], ys[static_cast<std::size_t>(j)]),
          Eigen::Vector2d(xs[static_cast<std::size_t>(i + 1)], ys[static_cast<std::size_t>(j + 1)]));
      child.side = childSide;
      child.obstacleFraction =
          std::clamp(coveredArea(child.bounds, coarse) / child.bounds.volume(), 0.0, 1.0);
      child.blocked = child.obstacleFraction > blockedThreshold_;
      children.push_back(child.id);
      cells_.push_back(std::move(child));
      touching_.emplace_back();
      neighbours_.emplace_back();
    }
  }
  Cell& parent = cells_[static_cast<std::size_t>(leaf)];
  parent.factor = factor;
  parent.children = children;
  leafCount_ += factor * factor - 1;

  // A child's sides lie on its parent's boundary or between siblings, so only the parent's
  // former side neighbours and the siblings can touch it.
  const std::vector<int> former = std::move(touching_[static_cast<std::size_t>(leaf)]);
  touching_[static_cast<std::size_t>(leaf)].clear();
  neighbours_[static_cast<std::size_t>(leaf)].clear();
  for (int n : former) {
    auto& list = touching_[static_cast<std::size_t>(n)];
    list.erase(std::remove(list.begin(), list.end(), leaf), list.end());
    for (int c : children) {
      if (sharesSide(c, n)) link(c, n);
    }
  }
  for (int j = 0; j < factor; ++j) {
    for (int i = 0; i < factor; ++i) {
      const int c = children[static_cast<std::size_t>(j * factor + i)];
      if (i + 1 < factor) link(c, children[static_cast<std::size_t>(j * factor + i + 1)]);
      if (j + 1 < factor) link(c, children[static_cast<std::size_t>((j + 1) * factor + i)]);
    }
  }
  for (int n : former) rebuildNeighbours(n);
  for (int c : children) rebuildNeighbours(c);
  ++revision_;
  return children;
}

std::vector<int> Decomposition::refine(const std::vector<int>& leaves, int factor) {
  std::vector<int> targets = leaves;
  std::sort(targets.begin(), targets.end());
  targets.erase(std::unique(targets.begin(), targets.end()), targets.end());
  std::vector<int> created;
  for (int leaf : targets) {
    const std::vector<int> children = refine(leaf, factor);
    created.insert(created.end(), children.begin(), children.end());
  }
  std::sort(created.begin(), created.end());
  return created;
}

std::vector<int> Decomposition::area(int id, int rings) const {
  std::vector<int> out;
  if (!isValid(id)) return out;
  rings = std::max(rings, 0);
  const int coarse = cell(id).coarse;
  const int row = coarse / cols_;
  const int col = coarse % cols_;
  for (int r = std::max(0, row - rings); r <= std::min(rows_ - 1, row + rings); ++r) {
    for (int c = std::max(0, col - rings); c <= std::min(cols_ - 1, col + rings); ++c) {
      const std::vector<int> below = descendantLeaves(r * cols_ + c);
      out.insert(out.end(), below.begin(), below.end());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool Decomposition::coversWorkspace(int id, int rings) const {
  if (!isValid(id)) return false;
  rings = std::max(rings, 0);
  const int coarse = cell(id).coarse;
  const int row = coarse / cols_;
  const int col = coarse % cols_;
  return row - rings <= 0 && row + rings >= rows_ - 1 && col - rings <= 0 && col + rings >= cols_ - 1;
}

int Decomposition::capacity(int leaf, double robotRadius) const {
  if (!std::isfinite(robotRadius) || robotRadius <= 0.0) {
    throw std::invalid_argument("decomposition: robotRadius must be positive");
  }
  if (!isValid(leaf) || !cell(leaf).isLeaf() || cell(leaf).blocked) return 0;
  const Cell& c = cell(leaf);
  const double diameter = 2.0 * robotRadius;
  const Eigen::Vector2d size = c.bounds.sizes();
  const double freeArea = c.bounds.volume() * (1.0 - c.obstacleFraction);
  // Clamp in double before converting: a tiny robot in a big cell must not overflow int.
  const double cap = static_cast<double>(std::numeric_limits<int>::max());
  const double byArea = std::min(cap, std::floor(freeArea / (diameter * diameter)));
  const double bySize = std::min(cap, std::floor(size.x() / diameter) * std::floor(size.y() / diameter));
  return std::max(1, static_cast<int>(std::min(byArea, bySize)));
}

void RegionGraph::syncCache() const {
  if (cacheValid_ && cachedRevision_ == dec_->revision()) return;
  hopsToTarget_.clear();
  maxStep_ = dec_->maxNeighbourDistance();
  cachedRevision_ = dec_->revision();
  cacheValid_ = true;
}

double RegionGraph::distance(int a, int b) const {
  if (!dec_->isValid(a) || !dec_->isValid(b)) return 0.0;
  syncCache();
  if (maxStep_ <= 0.0) return 0.0;
  return dec_->centreDistance(a, b) / maxStep_;
}

int RegionGraph::hopDistance(int from, int to) const {
  if (!dec_->isValid(from) || !dec_->isValid(to)) return -1;
  if (!dec_->cell(from).isLeaf() || !dec_->cell(to).isLeaf()) return -1;
  if (from == to) return 0;
  syncCache();
  auto it = hopsToTarget_.find(to);
  if (it == hopsToTarget_.end()) {
    std::vector<int> hops(static_cast<std::size_t>(dec_->cellCount()), -1);
    std::deque<int> queue{to};
    hops[static_cast<std::size_t>(to)] = 0;
    while (!queue.empty()) {
      const int v = queue.front();
      queue.pop_front();
      for (int n : dec_->neighbours(v)) {
        if (hops[static_cast<std::size_t>(n)] < 0) {
          hops[static_cast<std::size_t>(n)] = hops[static_cast<std::size_t>(v)] + 1;
          queue.push_back(n);
        }
      }
    }
    it = hopsToTarget_.emplace(to, std::move(hops)).first;
  }
  return it->second[static_cast<std::size_t>(from)];
}

}  // namespace cipher

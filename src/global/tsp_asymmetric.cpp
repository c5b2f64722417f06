// Iterated local search for asymmetric TSPs: only moves that keep each segment's direction, i.e.
// or-3opt segment exchanges (Or-opt is the case of one short segment), with segment-swap kicks.
#include <algorithm>
#include <cmath>

#include "global/tsp_internal.h"

namespace asip::tsp_internal {
namespace {

class DirectedTour {
 public:
  explicit DirectedTour(std::vector<int> order)
      : n_(static_cast<int>(order.size())), order_(std::move(order)), pos_(n_), buf_(n_) {
    for (int i = 0; i < n_; ++i) pos_[order_[i]] = i;
  }
  int size() const { return n_; }
  int At(int i) const { return order_[Wrap(i)]; }
  int Pos(int v) const { return pos_[v]; }
  int Next(int v) const { return order_[pos_[v] + 1 == n_ ? 0 : pos_[v] + 1]; }
  int Prev(int v) const { return order_[pos_[v] == 0 ? n_ - 1 : pos_[v] - 1]; }
  // Positions from u forward to v (0 if u == v).
  int Offset(int u, int v) const {
    const int off = pos_[v] - pos_[u];
    return off < 0 ? off + n_ : off;
  }
  const std::vector<int>& order() const { return order_; }

  // X = la nodes from position i, Y = the lb nodes after them; X Y becomes Y X.
  void SwapAdjacent(int i, int la, int lb) {
    int k = 0;
    for (int t = 0; t < lb; ++t) buf_[k++] = order_[Wrap(i + la + t)];
    for (int t = 0; t < la; ++t) buf_[k++] = order_[Wrap(i + t)];
    for (int t = 0; t < k; ++t) {
      const int p = Wrap(i + t);
      order_[p] = buf_[t];
      pos_[buf_[t]] = p;
    }
  }

  // Reverses the la nodes from position i (no shortcut through the complement: direction counts).
  void Reverse(int i, int la) {
    int j = Wrap(i + la - 1);
    for (int k = 0; k < la / 2; ++k) {
      const int u = order_[i], v = order_[j];
      order_[i] = v;
      pos_[v] = i;
      order_[j] = u;
      pos_[u] = j;
      if (++i == n_) i = 0;
      if (--j < 0) j = n_ - 1;
    }
  }

 private:
  int Wrap(int i) const { return i >= n_ ? i - n_ : i; }
  int n_;
  std::vector<int> order_;
  std::vector<int> pos_;
  std::vector<int> buf_;
};

// 2-opt with reversal is tried when sum |c(i,j) - c(j,i)| <= this * sum (|c(i,j)| + |c(j,i)|) over
// the candidate arcs.
constexpr double kMaxAsymmetryFor2Opt = 0.3;

struct Swap {
  int i, la, lb;  // lb < 0: Reverse(i, la)
};

class AsymmetricSearch {
 public:
  AsymmetricSearch(const CostView& cost, const Candidates& cand, const TspOptions& opts,
                   std::vector<int> order)
      : cost_(cost),
        cand_(cand),
        tour_(std::move(order)),
        n_(tour_.size()),
        in_queue_(n_, 0),
        rng_(opts.seed),
        eps_(cost.eps()),
        max_kick_(opts.kick_max_segment),
        opts_(opts) {
    // Reversals pay only when the costs are nearly symmetric: compare both directions of the
    // candidate arcs.
    double diff = 0.0, sum = 0.0;
    for (int v = 0; v < n_; ++v) {
      for (int w : cand_.out[v]) {
        diff += std::abs(c(v, w) - c(w, v));
        sum += std::abs(c(v, w)) + std::abs(c(w, v));
      }
    }
    use_2opt_ = diff <= kMaxAsymmetryFor2Opt * sum;
  }

  SearchStats Run(const SearchLimits& limits) {
    SearchStats stats;
    for (int i = 0; i < n_; ++i) Push(tour_.At(i));
    if (!LocalSearch(&limits)) {
      stats.status = TspStatus::kTimeLimit;
      best_ = tour_.order();
      return stats;
    }
    // Threshold accepting: the current tour may be this much longer than the last one.
    double nearest = 0.0;
    for (int v = 0; v < n_; ++v) nearest += c(v, cand_.out[v][0]);
    const double threshold = opts_.accept_worse * nearest / n_;
    const int max_l = std::max(1, std::min(max_kick_, (n_ - 2) / 2));
    auto undo = [&] {
      while (!log_.empty()) {
        const Swap s = log_.back();
        log_.pop_back();
        if (s.lb < 0) {
          tour_.Reverse(s.i, s.la);
        } else {
          tour_.SwapAdjacent(s.i, s.lb, s.la);
        }
      }
      dirty_ = true;
    };
    return IterateKicks(
        ClosedLength(cost_, tour_.order()), threshold, eps_, limits, &best_,
        [&] {
          log_.clear();
          return Kick(max_l);
        },
        [&] {
          LocalSearch(nullptr);
          return gain_;
        },
        undo, [&] { return tour_.order(); });
  }

  std::vector<int> order() const { return best_; }

 private:
  double c(int i, int j) const { return cost_(i, j); }

  void Push(int v) {
    if (in_queue_[v]) return;
    in_queue_[v] = 1;
    queue_.push_back(v);
  }

  bool LocalSearch(const SearchLimits* limits) {
    gain_ = 0.0;
    size_t head = 0;
    int64_t pops = 0;
    while (head < queue_.size()) {
      if (limits != nullptr && (++pops & 127) == 0 && limits->Expired()) {
        for (size_t k = head; k < queue_.size(); ++k) in_queue_[queue_[k]] = 0;
        queue_.clear();
        return false;
      }
      const int v = queue_[head++];
      in_queue_[v] = 0;
      double g = Or3From(v);
      if (g <= 0.0 && use_2opt_) g = TwoOptFrom(v);
      if (g > 0.0) {
        gain_ += g;
        if (limits != nullptr) log_.clear();
      }
      if (head > 4096 && 2 * head > queue_.size()) {
        queue_.erase(queue_.begin(), queue_.begin() + static_cast<long>(head));
        head = 0;
      }
    }
    queue_.clear();
    return true;
  }

  // Sequential or-3opt from arc a->b: remove a->b, c->d, e->f (in tour order), add a->d, c->f,
  // e->b, which exchanges the segments b..c and d..e without reversing anything.
  double Or3From(int a) {
    const int b = tour_.Next(a);
    const double ab = c(a, b);
    for (int d : cand_.out[a]) {
      const double g1 = ab - c(a, d);
      if (g1 <= eps_) break;
      if (d == b) continue;
      const int cc = tour_.Prev(d);
      const double g2 = g1 + c(cc, d);
      const int off_a = tour_.Offset(d, a);
      for (int f : cand_.out[cc]) {
        const double g3 = g2 - c(cc, f);
        if (g3 <= eps_) break;
        const int off_f = tour_.Offset(d, f);
        if (off_f < 1 || off_f > off_a) continue;
        const int e = tour_.Prev(f);
        const double gain = g3 + c(e, f) - c(e, b);
        if (gain > eps_) {
          Exchange(b, cc, d, e);
          for (int v : {a, b, cc, d, e, f}) Push(v);
          return gain;
        }
      }
    }
    return 0.0;
  }

  // Exchanges the adjacent segments b..c and d..e, moving whichever pair of the three segments of
  // the cycle is shortest (all three exchanges give the same cycle).
  void Exchange(int b, int cc, int d, int e) {
    const int l1 = tour_.Offset(b, cc) + 1, l2 = tour_.Offset(d, e) + 1, l3 = n_ - l1 - l2;
    Swap s{tour_.Pos(b), l1, l2};
    if (l2 + l3 < s.la + s.lb) s = {tour_.Pos(d), l2, l3};
    if (l3 > 0 && l3 + l1 < s.la + s.lb) s = {tour_.Pos(tour_.Next(e)), l3, l1};
    tour_.SwapAdjacent(s.i, s.la, s.lb);
    log_.push_back(s);
    dirty_ = true;
  }

  // Cost of the path from u forward to v, and of the same nodes travelled backwards.
  void PathCosts(int u, int v, double& fwd, double& bwd) {
    if (dirty_) {
      fwd_sum_.resize(n_ + 1);
      bwd_sum_.resize(n_ + 1);
      fwd_sum_[0] = bwd_sum_[0] = 0.0;
      for (int t = 0; t < n_; ++t) {
        const int x = tour_.At(t), y = tour_.At(t + 1);
        fwd_sum_[t + 1] = fwd_sum_[t] + c(x, y);
        bwd_sum_[t + 1] = bwd_sum_[t] + c(y, x);
      }
      dirty_ = false;
    }
    const int i = tour_.Pos(u), j = tour_.Pos(v);
    if (i <= j) {
      fwd = fwd_sum_[j] - fwd_sum_[i];
      bwd = bwd_sum_[j] - bwd_sum_[i];
    } else {
      fwd = fwd_sum_[n_] - fwd_sum_[i] + fwd_sum_[j];
      bwd = bwd_sum_[n_] - bwd_sum_[i] + bwd_sum_[j];
    }
  }

  // 2-opt with reversal, priced with the costs of the reversed path: a->b..c->d becomes
  // a->c..b->d. Tried with x as a (new arc x->c) and as b (new arc b->d from x).
  double TwoOptFrom(int x) {
    for (int side = 0; side < 2; ++side) {
      const int a = side == 0 ? x : tour_.Prev(x), b = side == 0 ? tour_.Next(x) : x;
      const double ab = c(a, b);
      for (int y : cand_.out[x]) {
        const int cc = side == 0 ? y : tour_.Prev(y), d = side == 0 ? tour_.Next(y) : y;
        const double g1 = ab - c(x, y);
        if (g1 <= eps_) break;
        if (cc == a || cc == b || d == a || b == d) continue;
        double fwd, bwd;
        PathCosts(b, cc, fwd, bwd);
        const double gain = ab + c(cc, d) + fwd - c(a, cc) - c(b, d) - bwd;
        if (gain > eps_) {
          const Swap s{tour_.Pos(b), tour_.Offset(b, cc) + 1, -1};
          tour_.Reverse(s.i, s.la);
          log_.push_back(s);
          dirty_ = true;
          for (int v : {a, b, cc, d}) Push(v);
          return gain;
        }
      }
    }
    return 0.0;
  }

  // Double bridge p X Y q -> p Y X q with |X|, |Y| <= max_l. Returns the length change.
  double Kick(int max_l) {
    const int l1 = 1 + rng_.Uniform(max_l), l2 = 1 + rng_.Uniform(max_l);
    const int i = rng_.Uniform(n_);
    const int p = tour_.At(i), x1 = tour_.At(i + 1), xl = tour_.At(i + l1),
              y1 = tour_.At(i + l1 + 1), yl = tour_.At(i + l1 + l2), q = tour_.At(i + l1 + l2 + 1);
    const double delta = c(p, y1) + c(yl, x1) + c(xl, q) - c(p, x1) - c(xl, y1) - c(yl, q);
    Exchange(x1, xl, y1, yl);
    for (int v : {p, x1, xl, y1, yl, q}) Push(v);
    return delta;
  }

  const CostView& cost_;
  const Candidates& cand_;
  DirectedTour tour_;
  int n_;
  std::vector<int> queue_;
  std::vector<char> in_queue_;
  std::vector<Swap> log_;
  std::vector<int> best_;
  std::vector<double> fwd_sum_, bwd_sum_;
  bool dirty_ = true;
  bool use_2opt_ = true;
  Rng rng_;
  double eps_;
  int max_kick_;
  const TspOptions& opts_;
  double gain_ = 0.0;
};

}  // namespace

SearchStats IteratedAsymmetricSearch(const CostView& cost, const Candidates& cand,
                                     const TspOptions& opts, const SearchLimits& limits,
                                     std::vector<int>& order) {
  AsymmetricSearch search(cost, cand, opts, std::move(order));
  const SearchStats stats = search.Run(limits);
  order = search.order();
  return stats;
}

}  // namespace asip::tsp_internal

// Iterated local search for symmetric TSPs on an array tour with a position index: LK-style chains
// of 2-opt moves (2-opt, 3-opt sequential), Or-opt with reversal, don't-look bits as a work queue,
// and segment-swap double-bridge kicks undone when they do not pay.
#include <algorithm>
#include <array>

#include "global/tsp_internal.h"

namespace asip::tsp_internal {
namespace {

// Breadth of the chain search at depth 1, 2, 3+ (alternatives tried for the added edge).
constexpr std::array<int, 3> kBreadth = {5, 3, 1};

class ArrayTour {
 public:
  explicit ArrayTour(std::vector<int> order)
      : n_(static_cast<int>(order.size())), order_(std::move(order)), pos_(n_) {
    for (int i = 0; i < n_; ++i) pos_[order_[i]] = i;
  }
  int size() const { return n_; }
  int At(int i) const { return order_[i]; }
  int Pos(int v) const { return pos_[v]; }
  int Next(int v) const {
    const int p = pos_[v] + 1;
    return order_[p == n_ ? 0 : p];
  }
  int Prev(int v) const {
    const int p = pos_[v];
    return order_[p == 0 ? n_ - 1 : p - 1];
  }
  const std::vector<int>& order() const { return order_; }

  // Reverses the forward path a..b, or equivalently (as a cycle) its complement if shorter.
  void ReversePath(int a, int b) {
    int i = pos_[a], j = pos_[b];
    int len = j - i + 1;
    if (len <= 0) len += n_;
    if (2 * len > n_) {
      const int ni = j + 1 == n_ ? 0 : j + 1;
      j = i == 0 ? n_ - 1 : i - 1;
      i = ni;
      len = n_ - len;
    }
    for (int k = 0; k < len / 2; ++k) {
      const int u = order_[i], v = order_[j];
      order_[i] = v;
      pos_[v] = i;
      order_[j] = u;
      pos_[u] = j;
      if (++i == n_) i = 0;
      if (--j < 0) j = n_ - 1;
    }
  }

  // Replaces edges {a,b}, {c,d} by {a,c}, {b,d}; b follows a and d follows c in one direction.
  void Make2Opt(int a, int b, int c, int d) {
    if (Next(a) == b) {
      ReversePath(b, c);
    } else {
      ReversePath(a, d);
    }
  }

 private:
  int n_;
  std::vector<int> order_;
  std::vector<int> pos_;
};

struct Move {
  int a, b, c, d;  // Make2Opt(a, b, c, d) was applied
};

class SymmetricSearch {
 public:
  SymmetricSearch(const CostView& cost, const Candidates& cand, const TspOptions& opts,
                  std::vector<int> order)
      : cost_(cost),
        cand_(cand),
        opts_(opts),
        tour_(std::move(order)),
        n_(tour_.size()),
        in_queue_(n_, 0),
        rng_(opts.seed),
        eps_(cost.eps()) {
    size_t widest = 1;
    for (const auto& l : cand_.out) widest = std::max(widest, l.size());
    alts_.assign(opts_.max_chain_depth + 1, std::vector<Alt>(widest));
    max_seg_ = std::min(opts_.or_opt_max_segment, n_ - 5);
  }

  SearchStats Run(const SearchLimits& limits) {
    SearchStats stats;
    for (int i = 0; i < n_; ++i) Push(tour_.At(i));
    if (!LocalSearch(&limits)) {
      stats.status = TspStatus::kTimeLimit;
      best_ = tour_.order();
      return stats;
    }
    double nearest = 0.0;
    for (int v = 0; v < n_; ++v) nearest += d(v, cand_.out[v][0]);
    const double threshold = opts_.accept_worse * nearest / n_;
    const int max_l = std::max(1, std::min(opts_.kick_max_segment, (n_ - 2) / 2));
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
        [&] { Undo(); }, [&] { return tour_.order(); });
  }

  const std::vector<int>& order() const { return best_; }

 private:
  struct Alt {
    int t3, t4;
    double g1, score;
  };

  double d(int i, int j) const { return cost_(i, j); }

  void Push(int v) {
    if (in_queue_[v]) return;
    in_queue_[v] = 1;
    queue_.push_back(v);
  }

  void Apply(int a, int b, int c, int dd) {
    tour_.Make2Opt(a, b, c, dd);
    log_.push_back({a, b, c, dd});
  }
  void UndoLast() {
    const Move m = log_.back();
    log_.pop_back();
    tour_.Make2Opt(m.a, m.c, m.b, m.d);
  }
  void Undo() {
    while (!log_.empty()) UndoLast();
  }

  // Processes the work queue until no node improves; gain_ accumulates the total gain. Returns
  // false if `limits` expired first (the initial descent only).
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
      const size_t mark = log_.size();
      double g = LkFrom(v);
      if (g <= 0.0) g = OrOpt(v);
      if (g > 0.0) {
        gain_ += g;
        Push(v);
        for (size_t k = mark; k < log_.size(); ++k) {
          Push(log_[k].a);
          Push(log_[k].b);
          Push(log_[k].c);
          Push(log_[k].d);
        }
        if (limits != nullptr) log_.clear();  // the initial descent is never undone
      }
      if (head > 4096 && 2 * head > queue_.size()) {
        queue_.erase(queue_.begin(), queue_.begin() + static_cast<long>(head));
        head = 0;
      }
    }
    queue_.clear();
    return true;
  }

  double LkFrom(int t1) {
    for (int t2 : {tour_.Next(t1), tour_.Prev(t1)}) {
      const double g = LkStep(t1, t2, d(t1, t2), 1);
      if (g > 0.0) return g;
    }
    return 0.0;
  }

  // One step of the chain: edge (t1, t2) is removed (t2 follows t1), g is the gain so far without
  // the closing edge (t2, t1). Adds (t2, t3), removes (t3, t4), closes with (t4, t1).
  double LkStep(int t1, int t2, double g, int depth) {
    const bool fwd = tour_.Next(t1) == t2;
    const int t2_succ = fwd ? tour_.Next(t2) : tour_.Prev(t2);
    std::vector<Alt>& alts = alts_[depth];
    int na = 0;
    for (int t3 : cand_.out[t2]) {
      const double g1 = g - d(t2, t3);
      if (g1 <= eps_) break;
      if (t3 == t1 || t3 == t2_succ) continue;
      const int t4 = fwd ? tour_.Prev(t3) : tour_.Next(t3);
      const double removed = d(t3, t4);
      const double close = g1 + removed - d(t4, t1);
      if (close > eps_) {
        Apply(t2, t1, t3, t4);
        return close;
      }
      alts[na++] = {t3, t4, g1, removed - d(t2, t3)};
    }
    if (depth >= opts_.max_chain_depth || na == 0) return 0.0;
    const int breadth = std::min(na, kBreadth[std::min<int>(depth, kBreadth.size()) - 1]);
    std::partial_sort(alts.begin(), alts.begin() + breadth, alts.begin() + na,
                      [](const Alt& a, const Alt& b) { return a.score > b.score; });
    for (int k = 0; k < breadth; ++k) {
      const Alt a = alts[k];
      Apply(t2, t1, a.t3, a.t4);
      const double g = LkStep(t1, a.t4, a.g1 + d(a.t3, a.t4), depth + 1);
      if (g > 0.0) return g;
      UndoLast();
    }
    return 0.0;
  }

  // Moves a segment of 1..max_seg_ nodes starting at s1 between two adjacent nodes elsewhere,
  // either way round, if that is shorter.
  double OrOpt(int s1) {
    for (int dir = 0; dir < 2; ++dir) {
      const bool fwd = dir == 0;
      auto succ = [&](int v) { return fwd ? tour_.Next(v) : tour_.Prev(v); };
      auto pred = [&](int v) { return fwd ? tour_.Prev(v) : tour_.Next(v); };
      int s2 = s1;
      for (int len = 1; len <= max_seg_; ++len) {
        if (len > 1) s2 = succ(s2);
        const int p = pred(s1), nx = succ(s2);
        const double removed = d(p, s1) + d(s2, nx) - d(p, nx);
        if (removed <= eps_) continue;
        auto in_seg = [&](int x) {
          int off = fwd ? tour_.Pos(x) - tour_.Pos(s1) : tour_.Pos(s1) - tour_.Pos(x);
          if (off < 0) off += n_;
          return off < len;
        };
        for (int e = 0; e < (len == 1 ? 1 : 2); ++e) {
          const int end = e == 0 ? s1 : s2, other = e == 0 ? s2 : s1;
          for (int c : cand_.out[end]) {
            const double g1 = removed - d(c, end);
            if (g1 <= eps_) break;
            if (in_seg(c)) continue;
            for (int f : {tour_.Next(c), tour_.Prev(c)}) {
              if (in_seg(f)) continue;
              const double gain = g1 + d(c, f) - d(other, f);
              if (gain > eps_) {
                MoveSegment(p, s1, s2, nx, end, c, f, fwd, len);
                return gain;
              }
            }
          }
        }
      }
    }
    return 0.0;
  }

  // Executes the Or-opt move found above: the segment p->s1..s2->nx (direction fwd) goes between
  // c and f with `end` next to c and the other end next to f.
  void MoveSegment(int p, int s1, int s2, int nx, int end, int c, int f, bool fwd, int len) {
    auto partner = [&](int x) { return x == end ? c : f; };
    const int c_succ = fwd ? tour_.Next(c) : tour_.Prev(c);
    int cc = c_succ == f ? c : f;  // cc -> dd in the direction p -> s1
    int dd = cc == c ? f : c;
    if (dd == p) {  // look at it from the other side
      std::swap(p, nx);
      std::swap(s1, s2);
      std::swap(cc, dd);
    }
    const bool same_orientation = partner(s1) == cc;
    Apply(p, s1, cc, dd);
    if (cc != nx) Apply(p, cc, nx, s2);
    if (same_orientation && len > 1) Apply(cc, s2, s1, dd);
  }

  // Segment-swap double bridge p X Y q -> p Y X q with |X|, |Y| <= max_l. Returns the length
  // change.
  double Kick(int max_l) {
    const int l1 = 1 + rng_.Uniform(max_l), l2 = 1 + rng_.Uniform(max_l);
    const int i = rng_.Uniform(n_);
    auto at = [&](int k) { return tour_.At((i + k) % n_); };
    const int p = at(0), x1 = at(1), xl = at(l1), y1 = at(l1 + 1), yl = at(l1 + l2),
              q = at(l1 + l2 + 1);
    const double delta = d(p, y1) + d(yl, x1) + d(xl, q) - d(p, x1) - d(xl, y1) - d(yl, q);
    Apply(p, x1, xl, y1);
    Apply(x1, y1, yl, q);
    Apply(p, xl, y1, q);
    for (int v : {p, x1, xl, y1, yl, q}) Push(v);
    return delta;
  }

  const CostView& cost_;
  const Candidates& cand_;
  const TspOptions& opts_;
  ArrayTour tour_;
  int n_;
  int max_seg_ = 3;
  std::vector<int> queue_;
  std::vector<char> in_queue_;
  std::vector<Move> log_;
  std::vector<int> best_;
  std::vector<std::vector<Alt>> alts_;
  Rng rng_;
  double eps_;
  double gain_ = 0.0;
};

}  // namespace

SearchStats IteratedSymmetricSearch(const CostView& cost, const Candidates& cand,
                                    const TspOptions& opts, const SearchLimits& limits,
                                    std::vector<int>& order) {
  SymmetricSearch search(cost, cand, opts, std::move(order));
  const SearchStats stats = search.Run(limits);
  order = search.order();
  return stats;
}

}  // namespace asip::tsp_internal

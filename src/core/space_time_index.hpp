#pragma once
/// \file Per-cell space-time index of published trajectories: cell -> intervals with vehicle and decision,
/// so a conflict query costs the entries of one cell rather than a scan over all vehicles.
///
/// A cell lists its stays in publish order (the order AHA and WHCA read them in). Replacing a vehicle's trajectory
/// does not search the cells it leaves: its old entries are marked dead in O(1) per cell (their publish serial is no
/// longer the vehicle's) and dropped when dead entries are the majority of a cell's list, which keeps the order of
/// the live ones. Readers see only live entries.
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <vector>

#include "src/core/trajectory.hpp"

namespace hw {

/// One vehicle's predicted stay in a cell.
struct StayInterval {
  int vehicle = -1;             ///< owner of the trajectory
  float t_in = 0.0f;            ///< estimated entry time, s
  float t_out = 0.0f;           ///< estimated exit time, s (infinity for the final rest)
  Decision d = Decision::Wait;  ///< decision the vehicle takes in that cell
  DiscreteState s;              ///< discrete state in that cell
};

/// Cell -> stays of published trajectories, updated when a trajectory is published.
class SpaceTimeIndex {
  struct Entry {
    int vehicle;
    float t_in, t_out;
    std::uint32_t serial;  // publish that stored it; live while it is the vehicle's current one
    Decision d;
    Orient r;
  };

 public:
  /// The live stays of one cell, in publish order (a forward range of StayInterval values).
  class Stays {
   public:
    /// Forward iterator over the live entries (dereferences to a StayInterval value).
    class iterator {
     public:
      using iterator_category = std::forward_iterator_tag;  ///< a forward range
      using value_type = StayInterval;                       ///< what it yields
      using difference_type = std::ptrdiff_t;               ///< distance type
      using pointer = void;                                  ///< no addressable element
      using reference = StayInterval;                        ///< yields values
      iterator() = default;
      /// The stay it is at.
      StayInterval operator*() const { return {p_->vehicle, p_->t_in, p_->t_out, p_->d, {cell_, p_->r}}; }
      /// Next live stay.
      iterator& operator++() {
        ++p_;
        skip();
        return *this;
      }
      /// Next live stay (postfix).
      iterator operator++(int) {
        iterator old = *this;
        ++*this;
        return old;
      }
      /// Same position.
      friend bool operator==(const iterator& a, const iterator& b) { return a.p_ == b.p_; }

     private:
      friend class Stays;
      iterator(const Entry* p, const Entry* e, const std::uint32_t* live, Cell c) : p_(p), e_(e), live_(live), cell_(c) {
        skip();
      }
      void skip() {
        while (p_ != e_ && live_[p_->vehicle] != p_->serial) ++p_;
      }
      const Entry* p_ = nullptr;
      const Entry* e_ = nullptr;
      const std::uint32_t* live_ = nullptr;
      Cell cell_;
    };
    /// First live stay.
    iterator begin() const { return {b_, e_, live_, cell_}; }
    /// Past the last stay.
    iterator end() const { return {e_, e_, live_, cell_}; }
    /// Number of live stays (O(1)).
    std::size_t size() const { return size_; }
    /// No live stay.
    bool empty() const { return size_ == 0; }
    /// The first live stay (the range must not be empty).
    StayInterval front() const { return *begin(); }
    /// The last live stay (the range must not be empty).
    StayInterval back() const {
      const Entry* p = e_;
      do --p;
      while (live_[p->vehicle] != p->serial);
      return *iterator(p, e_, live_, cell_);
    }
    /// The k-th live stay, O(k) (for tests; loops should iterate).
    StayInterval operator[](std::size_t k) const {
      iterator it = begin();
      while (k-- > 0) ++it;
      return *it;
    }

   private:
    friend class SpaceTimeIndex;
    Stays(const Entry* b, const Entry* e, const std::uint32_t* live, Cell c, std::size_t n)
        : b_(b), e_(e), live_(live), cell_(c), size_(n) {}
    const Entry* b_;
    const Entry* e_;
    const std::uint32_t* live_;
    Cell cell_;
    std::size_t size_;
  };

  /// An empty index with no cells and no vehicles.
  SpaceTimeIndex() = default;
  /// An empty index over the cells of `grid` for `vehicles` vehicles.
  SpaceTimeIndex(const Grid& grid, int vehicles);
  /// Replaces vehicle v's entries with those of trajectory `tr` (cells indexed by `grid`).
  void publish(const Grid& grid, int v, const Trajectory& tr);
  /// Removes vehicle v's entries.
  void clear(int v);
  /// Live stays recorded in a cell (dense index), in publish order.
  Stays stays(int cell) const {
    const Slot& s = cells_[cell];
    return {s.list.data(), s.list.data() + s.list.size(), live_.data(), cell_of_[cell], s.list.size() - s.dead};
  }

 private:
  struct Slot {
    std::vector<Entry> list;  // live and dead entries, in publish order
    std::uint32_t dead = 0;   // dead entries in list
  };
  struct Touch {
    int cell;
    std::uint32_t entries;  // entries of the vehicle's current publish in that cell
  };
  void compact(Slot& s);
  void renumber();

  std::vector<Slot> cells_;
  std::vector<Cell> cell_of_;               // dense index -> cell (the entries do not repeat it)
  std::vector<std::uint32_t> live_;         // per vehicle: serial of its current publish (0: none)
  std::vector<std::vector<Touch>> touched_;  // per vehicle: cells holding entries of its current publish
  struct Mark {
    std::uint32_t serial = 0;  // publish being built when the cell was last listed in touched_
    std::uint32_t pos = 0;     // its position in touched_[v]
  };
  std::vector<Mark> mark_;                  // per cell
  std::uint32_t serial_ = 0;                // publishes so far
};

}  // namespace hw

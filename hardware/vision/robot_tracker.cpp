// SPDX-License-Identifier: MIT
#include "hardware/vision/robot_tracker.h"

#include <lemon/matching.h>
#include <lemon/smart_graph.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace gs::hardware::vision {
namespace {

constexpr double kAlpha = 0.7;         // alpha-beta filter: position gain
constexpr double kBeta = 0.1;          // velocity gain (kilobots wander: a low one)
constexpr double kWeightScale = 1e10;  // m^2 -> integer weights (0.01 mm^2 resolution)

double dist2(cv::Point2d a, cv::Point2d b) { return (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y); }

}  // namespace

RobotTracker::RobotTracker(const TrackerOptions& o) : opt_(o) {
  if (!(o.gate_m > 0 && o.max_gate_m >= o.gate_m && o.hide_s >= 0 && o.confirm_hits >= 1 && o.max_speed_mps >= 0))
    throw Error("tracker: gate, hide time, speed cap and confirmations must be positive");
}

int RobotTracker::live_tracks() const {
  int n = 0;
  for (const auto& t : tracks_) n += t.id >= 0;
  return n;
}

std::vector<cv::Point2d> RobotTracker::predict(double t) const {
  std::vector<cv::Point2d> out;
  for (int pass = 0; pass < 2; ++pass)
    for (const auto& k : tracks_)
      if ((k.id >= 0) == (pass == 0)) out.push_back(k.p + k.v * std::max(0.0, t - k.t_last));
  return out;
}

void RobotTracker::update(double t, const std::vector<cv::Point2d>& det, std::vector<TrackedRobot>& out) {
  out.clear();
  if (have_t_ && !(t > last_t_)) throw Error("tracker: frame times must increase");
  // The first frame's detections get ids at once: there is no track to confuse them with.
  const bool first = !have_t_;
  have_t_ = true;
  last_t_ = t;

  // The bipartite graph of (track, detection) pairs within each track's gate.
  lemon::SmartGraph g;
  std::vector<lemon::SmartGraph::Node> tn, dn;
  for (std::size_t i = 0; i < tracks_.size(); ++i) tn.push_back(g.addNode());
  for (std::size_t j = 0; j < det.size(); ++j) dn.push_back(g.addNode());
  lemon::SmartGraph::EdgeMap<long long> weight(g);
  struct Pair {
    std::size_t track, det;
  };
  std::vector<Pair> pairs;
  lemon::SmartGraph::EdgeMap<int> pair_of(g);
  const double gmax2 = opt_.max_gate_m * opt_.max_gate_m;
  std::vector<cv::Point2d> pred(tracks_.size());
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    const auto& k = tracks_[i];
    const double gap = t - k.t_last;
    pred[i] = k.p + k.v * gap;
    const double gate = std::min(opt_.max_gate_m, opt_.gate_m + opt_.max_speed_mps * gap);
    for (std::size_t j = 0; j < det.size(); ++j) {
      const double d2 = dist2(pred[i], det[j]);
      if (d2 > gate * gate) continue;
      // A confirmed track is preferred over a tentative one at the same distance.
      const double w = gmax2 - d2 + (k.id >= 0 ? gmax2 : 0.0);
      const auto e = g.addEdge(tn[i], dn[j]);
      weight[e] = std::max(1LL, (long long)std::llround(w * kWeightScale));
      pair_of[e] = int(pairs.size());
      pairs.push_back({i, j});
    }
  }
  std::vector<int> det_track(det.size(), -1), track_det(tracks_.size(), -1);
  if (!pairs.empty()) {
    lemon::MaxWeightedMatching<lemon::SmartGraph, lemon::SmartGraph::EdgeMap<long long>> m(g, weight);
    m.run();
    for (lemon::SmartGraph::EdgeIt e(g); e != lemon::INVALID; ++e)
      if (m.matching(e)) {
        const auto& p = pairs[std::size_t(pair_of[e])];
        track_det[p.track] = int(p.det);
        det_track[p.det] = int(p.track);
      }
  }

  // Matched tracks: filter update; confirmation; gaps.
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    auto& k = tracks_[i];
    const int j = track_det[i];
    if (j < 0) {
      k.missed_last = true;
      continue;
    }
    const cv::Point2d z = det[std::size_t(j)];
    const double dt = t - k.t_last;
    const cv::Point2d r = z - pred[i];
    if (k.id >= 0 && std::sqrt(dist2(z, pred[i])) > opt_.robot_radius_m) {
      ++summary_.long_jumps;
      ++summary_.estimated_switches;
    }
    k.p = pred[i] + kAlpha * r;
    if (dt > 0) k.v += (kBeta / dt) * r;
    const double sp = std::hypot(k.v.x, k.v.y);
    if (sp > opt_.max_speed_mps) k.v *= opt_.max_speed_mps / sp;
    if (k.id >= 0 && k.missed_last) ++summary_.gaps_bridged;
    k.missed_last = false;
    k.t_last = t;
    ++k.hits;
    if (k.id < 0 && k.hits >= opt_.confirm_hits) {
      k.id = next_id_++;
      ++summary_.tracks_started;
      for (const auto& l : recently_lost_)
        if (t - l.t <= 2 * opt_.hide_s && std::sqrt(dist2(l.p, k.p)) < 4 * opt_.robot_radius_m) {
          ++summary_.reacquired;
          ++summary_.estimated_switches;
          break;
        }
    }
    if (k.id >= 0) out.push_back({k.id, z});
  }
  // Unmatched detections start tentative tracks, unless they sit on a live track's prediction
  // (a second detection of a robot already tracked).
  for (std::size_t j = 0; j < det.size(); ++j) {
    if (det_track[j] >= 0) continue;
    bool on_track = false;
    for (std::size_t i = 0; i < pred.size() && !on_track; ++i)
      on_track = dist2(pred[i], det[j]) < 1.44 * opt_.robot_radius_m * opt_.robot_radius_m;
    if (on_track) continue;
    Track k;
    k.p = det[j];
    k.v = {0, 0};
    k.t_last = k.t_first = t;
    k.hits = 1;
    if (opt_.confirm_hits <= 1 || first) {
      k.id = next_id_++;
      ++summary_.tracks_started;
      out.push_back({k.id, det[j]});
    }
    tracks_.push_back(k);
  }
  // Ends: lost confirmed tracks, stale tentative ones.
  std::vector<Track> keep;
  keep.reserve(tracks_.size());
  for (auto& k : tracks_) {
    if (k.id >= 0 && t - k.t_last > opt_.hide_s) {
      ++summary_.tracks_lost;
      recently_lost_.push_back({k.p, t});
      continue;
    }
    if (k.id < 0 && t - k.t_first > opt_.confirm_window_s && k.hits < opt_.confirm_hits) {
      ++summary_.tentative_dropped;
      continue;
    }
    keep.push_back(k);
  }
  tracks_.swap(keep);
  recently_lost_.erase(std::remove_if(recently_lost_.begin(), recently_lost_.end(),
                                      [&](const Lost& l) { return t - l.t > 2 * opt_.hide_s; }),
                       recently_lost_.end());
  std::sort(out.begin(), out.end(), [](const TrackedRobot& a, const TrackedRobot& b) { return a.id < b.id; });
}

}  // namespace gs::hardware::vision

// "The paper says / we measured": one verdict per claim that Section 4 of the paper makes about
// its results (MODEL.md §7), computed from the simulated signals, never hard-coded.
//
// Vague words are made quantitative, and the numbers are ClaimThresholds (shown in the report):
//  - "about X s": the measured time is <= about_factor·X (default 1.2·X).
//  - "converges by X": settle_time_within the metrics' settle band, over the whole horizon for
//    Scenario 1 and over [0, first disturbance step] for Scenario 2 (later steps knock every loop
//    out of any tight band for a moment, which the paper's sentence is not about).
//  - "overshoot" of a tracking error: analysis::ChannelMetrics::overshoot.
//  - "tracks worst": the largest IAE of the tracking error, in every channel.
//  - "λ leaves zero and returns to zero": max(|λ1|,|λ2|) exceeds lambda_active within the first
//    second, and falls below lambda_return_rel × its peak for good before the horizon's last
//    second. (Sampling cannot tell finite-time from asymptotic convergence; the time is reported.)
//  - an estimate "jumps sharply at the start": its peak |d̂| over [0, 0.5] s exceeds
//    jump_ratio × the true peak |d| there.
//  - an estimate "overshoots at a step": step_overshoot over 0.5 s after the step > overshoot_step
//    (of the step's size); "without overshoot": <= no_overshoot at every step, and its peak over
//    the first second is at most (1 + no_overshoot) × the true peak.
//  - "smooth / without chattering": excess_variation of d̂ over d after observer_after is
//    <= smooth_excess_tv; "chatters": > smooth_excess_tv. The number of slope reversals (dead band
//    reversal_dead_band) is reported beside it.
//  - an observer "responds faster": smaller settle_time_within of d̂ − d in a band of
//    estimate_band_rel × max|d|.
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis/metrics.h"
#include "controllers/homogeneous_observer.h"
#include "controllers/simulation.h"

namespace quadcert::studies {

struct ChannelSignals {
  std::vector<double> err;       ///< tracking error x1 − x1d, rad
  std::vector<double> lambda1, lambda2;
  std::vector<double> d, dhat_obs;  ///< true disturbance and the observer's estimate, rad/s²
};

/// One closed-loop run, full rate.
struct RunSignals {
  std::string id, label;
  std::vector<double> t;
  std::array<ChannelSignals, 3> ch;
  analysis::RunMetrics metrics{};
};
RunSignals run_signals(std::string id, std::string label, const std::vector<controllers::Record>& records,
                       const analysis::RunMetrics& metrics);

struct Fig3Signals {
  std::vector<double> t, d, dhat_fdo, dhat_hom;
};
Fig3Signals fig3_signals(const std::vector<controllers::ScalarRecord>& records);

struct ClaimInputs {
  RunSignals s1_facm, s1_ndi;                  ///< Scenario 1
  RunSignals s2_fdoacm, s2_facm, s2_ccfntsm;   ///< Scenario 2 (s2_facm: no observer)
  std::vector<double> s2_steps;                ///< times of the Scenario 2 disturbance's jumps, s
  Fig3Signals fig3;
  double settle_band = 0.01;   ///< rad (metrics.settle_band)
  double observer_after = 1.0; ///< s (metrics.observer_after)
};

struct ClaimThresholds {
  double about_factor = 1.2;
  double lambda_active = 1e-6;
  double lambda_return_rel = 1e-3;
  double jump_ratio = 2.0;
  double overshoot_step = 0.10;
  double no_overshoot = 0.05;
  double smooth_excess_tv = 0.05;
  double reversal_dead_band = 1.0;  ///< rad/s³
  double estimate_band_rel = 0.05;
  nlohmann::json to_json() const;
};

enum class Verdict { kHolds, kFails, kUndetermined };
std::string_view to_string(Verdict v);

struct Claim {
  std::string id;          ///< e.g. "S1.settle"
  std::string scenario;    ///< "Scenario 1", "Scenario 2", "Fig. 3"
  std::string figure;      ///< the paper's figure(s)
  std::string paper;       ///< what the paper says
  std::string measured;    ///< what we measured, in words and numbers
  std::string definition;  ///< how the verdict is decided
  Verdict verdict = Verdict::kUndetermined;
  nlohmann::json values;   ///< the numbers behind `measured`
};

std::vector<Claim> evaluate_claims(const ClaimInputs& in, const ClaimThresholds& th = {});

nlohmann::json claims_json(const std::vector<Claim>& claims);

}  // namespace quadcert::studies

// SPDX-License-Identifier: MIT
#pragma once
/// The joint parameters of the paper (Nakagawa & Ohta 2003, Tables 1 and 2; docs/method.md
/// section 5), converted to SI (N, m) in one place: `table_kN` and `table_mm` below. The
/// tables give loads in kN and displacements in mm; nothing else in edem converts units.
///
///     auto nail  = edem::paper::cn50<double>();            // trilinear::params<double>
///     auto clamp = edem::paper::c120<double>();            // pentalinear::params<double>
///     auto nail2 = edem::paper::cn50<double>(0.030);       // D3 = 30 mm (sensitivity study)
///
/// **CN50 D3 is not in the source** (illegible in the extraction). The default,
/// `cn50_d3_default_mm` = 25 mm, is an assumption, chosen so that:
/// - D3 lies well past the peak (D2 = 15 mm) and the straight descending branch to
///   P3 = 1.25 kN = 0.71 P2 is gentle: it crosses 0.8 Pmax (1.40 kN) at 22 mm. Single-shear
///   tests of CN50 nails through 9 mm structural plywood into 2x4 lumber in Japanese practice
///   (the nailed-joint data behind the platform-frame ("2x4", wood-frame construction)
///   design guidance, and the characteristic-value method of docs/method.md section 7, which
///   defines the ultimate slip as the post-peak fall to 0.8 Pmax) typically reach that point
///   at about 20-25 mm slip, with tests run to about 25-30 mm. This is an engineering
///   judgement from that body of test data, not a value quoted from a specific table: no
///   source could be consulted offline when this was written.
/// - Since P3 (< 0.8 P2) is the load AT D3, D3 must lie past the 0.8 Pmax point: 25 mm is
///   in the middle of the 20-30 mm range and keeps D3 - D2 (10 mm) of the same order as the
///   frame joints' (5-20 mm in Table 2).
/// Pass your own D3 [m] to cn50() and report the sensitivity (docs/method.md section 5 asks for
/// it).
///
/// Table 2's compression side (P4, P5, D4, D5: wood embedment) continues past D5 as the
/// paper does not say: `continuation::hold` by default, `continuation::extend` on request.

#include "../laws/backbone.hpp"
#include "../laws/bearing.hpp"
#include "../laws/pentalinear.hpp"
#include "../laws/trilinear.hpp"

namespace edem::paper {

/// The unit conversion of the tables, done here only.
template <class S>
constexpr S table_kN(double kN) {
  return static_cast<S>(kN * 1000.0);  // kN -> N
}
template <class S>
constexpr S table_mm(double mm) {
  return static_cast<S>(mm / 1000.0);  // mm -> m
}

/// Default D3 of the CN50 nailed joint [mm]: an assumption (see the file comment).
inline constexpr double cn50_d3_default_mm = 25.0;

/// CN50 nail, plywood to timber (Table 1): P1 0.75, P2 1.75, P3 1.25 kN; D1 0.6, D2 15.0 mm;
/// D3 [m] defaults to cn50_d3_default_mm (assumption). Throws if d3 <= D2.
template <class S = double>
trilinear::params<S> cn50(S d3 = table_mm<S>(cn50_d3_default_mm)) {
  const trilinear::params<S> p{
      table_mm<S>(0.6), table_kN<S>(0.75), table_mm<S>(15.0), table_kN<S>(1.75), d3,
      table_kN<S>(1.25)};
  trilinear::validate(p);
  return p;
}

}  // namespace edem::paper

namespace edem::detail {
/// One row of Table 2 (kN, mm) as pentalinear params in SI.
template <class S>
pentalinear::params<S> paper_table2_row(double P1, double P2, double P3, double P4, double P5,
                                        double D1, double D2, double D3, double D4, double D5,
                                        continuation beyond_d5) {
  using paper::table_kN;
  using paper::table_mm;
  const pentalinear::params<S> p{table_mm<S>(D1), table_kN<S>(P1), table_mm<S>(D2), table_kN<S>(P2),
                                 table_mm<S>(D3), table_kN<S>(P3), table_mm<S>(D4), table_kN<S>(P4),
                                 table_mm<S>(D5), table_kN<S>(P5), beyond_d5};
  pentalinear::validate(p);
  return p;
}
}  // namespace edem::detail

namespace edem::paper {

// Table 2, in the table's column order P1 P2 P3 P4 P5 [kN], D1 D2 D3 D4 D5 [mm].

/// S-HD20 hold-down fastener (Table 2).
template <class S = double>
pentalinear::params<S> s_hd20(continuation beyond_d5 = continuation::hold) {
  return edem::detail::paper_table2_row<S>(21.5, 41.4, 40.0, 12.0, 25.0, 5.19, 25.0, 40.0, 2.00,
                                           16.0, beyond_d5);
}

/// CPT corner fastener (Table 2).
template <class S = double>
pentalinear::params<S> cpt(continuation beyond_d5 = continuation::hold) {
  return edem::detail::paper_table2_row<S>(8.16, 14.2, 10.00, 12.0, 25.0, 0.690, 10.0, 30.0, 2.00,
                                           16.0, beyond_d5);
}

/// C120 iron clamp (Table 2), used between columns and sill/beam in the wall test.
template <class S = double>
pentalinear::params<S> c120(continuation beyond_d5 = continuation::hold) {
  return edem::detail::paper_table2_row<S>(3.20, 8.50, 6.00, 12.0, 25.0, 0.500, 13.0, 18.0, 2.00,
                                           16.0, beyond_d5);
}

/// The tension side of a Table 2 row alone (P1..P3, D1..D3) as trilinear params: for a
/// fastener whose compression goes through a separate bearing (tension_only<trilinear>).
template <class S = double>
trilinear::params<S> tension_side(const pentalinear::params<S>& row) {
  const trilinear::params<S> p{row.d1, row.p1, row.d2, row.p2, row.d3, row.p3};
  trilinear::validate(p);
  return p;
}

/// The compression side of a Table 2 row (P4, P5, D4, D5) as bearing params. The three
/// fasteners of Table 2 share it (12 kN at 2 mm, 25 kN at 16 mm): it is the embedment of the
/// column end into the sill that the paper took from the literature (its ref. 4), not a
/// property of the fastener. Past D5 `hold` (the paper is silent) or `extend`.
template <class S = double>
bearing::params<S> compression_side(const pentalinear::params<S>& row) {
  const bearing::params<S> p{row.d4, row.p4, row.d5, row.p5, row.beyond_d5};
  bearing::validate(p);
  return p;
}

}  // namespace edem::paper

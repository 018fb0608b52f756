// The engine's closed forms of the clipped spring-dashpot (core/restitution_model.hpp)
// pinned to values found without them: the RK4 oscillator of reference_oscillator.hpp, the
// textbook unclipped formulas, and the tables of PHYSICS-NOTES.md. Only k, m*, e and the
// textbook gamma(e) written in reference_oscillator.hpp go into the references.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/restitution_model.hpp"
#include "validation/reference_oscillator.hpp"

namespace crater {
namespace {

constexpr double kStiffness = 2.5e6;  // N/m
// A 1.5 mm glass disk (2500 kg/m^3, 1.5 mm thick) on a wall: m* = m [kg].
const double kMass = 2500.0 * std::numbers::pi * 0.75e-3 * 0.75e-3 * 1.5e-3;
const double kOmega0 = std::sqrt(kStiffness / kMass);

double zetaOf(double gamma) { return reference::dampingRatio(kStiffness, kMass, gamma); }

// Relative closeness for the comparisons of exact numbers with the RK4 reference, whose
// error is below 1e-10 at its step.
constexpr double kTight = 1e-8;

void expectClose(double engine, double reference, const char* what, double e) {
  EXPECT_NEAR(engine, reference, kTight * std::abs(reference)) << what << ", e = " << e;
}

// The reference itself: unclipped, it must reproduce the textbook e(zeta) and t_c for any
// damping below critical, and the elastic contact's half period and impulse 2 m v0.
TEST(ReferenceOscillator, UnclippedMatchesTheTextbook) {
  for (double e : {0.05, 0.1, 0.3, 0.5, 0.9, 0.999}) {
    const double gamma = reference::textbookGamma(kStiffness, kMass, e);
    const reference::OneContact c = reference::integrateContact(kStiffness, kMass, gamma, 1.0, false);
    EXPECT_NEAR(reference::textbookRestitution(zetaOf(gamma)), e, 1e-13) << "e = " << e;
    EXPECT_NEAR(c.restitution, e, 1e-9 * e) << "e = " << e;
    const double tc = reference::textbookContactTime(kStiffness, kMass, gamma);
    EXPECT_NEAR(c.contact_time, tc, 1e-9 * tc) << "e = " << e;
    EXPECT_NEAR(c.normal_impulse, kMass * (1.0 + e), 1e-9 * kMass) << "e = " << e;
  }
  const reference::OneContact elastic = reference::integrateContact(kStiffness, kMass, 0.0, 1.0, true);
  EXPECT_NEAR(elastic.restitution, 1.0, 1e-10);
  EXPECT_NEAR(elastic.contact_time * kOmega0, std::numbers::pi, 1e-9);
  EXPECT_NEAR(elastic.elastic_impulse, 2.0 * kMass, 1e-9 * kMass);
}

// Small damping: the clipped force ends tau = gamma / k = 2 zeta / omega_0 before the
// overlap would, and skips the attractive impulse k v tau^2 / 2 of that tail, so
//   t_c(clipped) = t_c(textbook) - 2 zeta / omega_0,  e(clipped) = e(textbook) (1 + 2 zeta^2),
// to leading order. Both the reference and the engine must show these limits.
TEST(ReferenceOscillator, ClippedTendsToTheTextbookAtSmallDamping) {
  for (double zeta : {1e-3, 3e-3}) {
    const double gamma = 2.0 * zeta * std::sqrt(kMass * kStiffness);
    const double e_text = reference::textbookRestitution(zeta);
    const double tc_text = reference::textbookContactTime(kStiffness, kMass, gamma);
    const reference::OneContact ref = reference::integrateContact(kStiffness, kMass, gamma, 1.0, true);
    EXPECT_NEAR((ref.restitution / e_text - 1.0) / (zeta * zeta), 2.0, 0.02) << "zeta " << zeta;
    EXPECT_NEAR((tc_text - ref.contact_time) * kOmega0 / zeta, 2.0, 0.02) << "zeta " << zeta;
    const ClippedCollision engine = clippedCollision(zeta);
    EXPECT_NEAR((engine.restitution / e_text - 1.0) / (zeta * zeta), 2.0, 0.02) << "zeta " << zeta;
    EXPECT_NEAR((tc_text * kOmega0 - engine.duration) / zeta, 2.0, 0.02) << "zeta " << zeta;
  }
}

// clippedCollision at the textbook damping of each e (under- and near-critical damping)
// against the reference integrated with that same gamma.
TEST(RestitutionModel, ClippedCollisionMatchesTheReferenceAtTheTextbookDamping) {
  for (double e : {0.01, 0.05, 0.1, 0.35, 0.5, 0.6, 0.9, 0.99}) {
    const double gamma = reference::textbookGamma(kStiffness, kMass, e);
    const reference::OneContact ref = reference::integrateContact(kStiffness, kMass, gamma, 1.0, true);
    const ClippedCollision engine = clippedCollision(zetaOf(gamma));
    expectClose(engine.restitution, ref.restitution, "restitution", e);
    expectClose(engine.duration, ref.contact_time * kOmega0, "contact time", e);
    expectClose(engine.overlap_duration, ref.overlap_time * kOmega0, "overlap time", e);
    expectClose(engine.elastic_impulse, ref.elastic_impulse / kMass, "elastic impulse", e);
    expectClose(engine.total_impulse, ref.normal_impulse / kMass, "total impulse", e);
  }
}

// dampingRatioForRestitution against the reference's own inversion of its RK4 e(gamma),
// down to the overdamped contacts (e = 0.01, 0.05 need zeta > 1); and clippedCollision at
// that damping, which covers its overdamped branch and the critical band (zeta near 1).
TEST(RestitutionModel, DampingForRestitutionMatchesTheReferenceInversion) {
  for (double e : {0.01, 0.05, 0.1, 0.3, 0.5, 0.7, 0.9, 0.99}) {
    const double gamma = reference::clippedGamma(kStiffness, kMass, e);
    EXPECT_NEAR(dampingRatioForRestitution(e), zetaOf(gamma), kTight * zetaOf(gamma)) << "e = " << e;
    const reference::OneContact ref = reference::integrateContact(kStiffness, kMass, gamma, 1.0, true);
    const ClippedCollision engine = clippedCollision(zetaOf(gamma));
    expectClose(engine.restitution, e, "restitution", e);
    expectClose(engine.duration, ref.contact_time * kOmega0, "contact time", e);
    expectClose(engine.overlap_duration, ref.overlap_time * kOmega0, "overlap time", e);
    expectClose(engine.elastic_impulse, ref.elastic_impulse / kMass, "elastic impulse", e);
  }
  EXPECT_GT(zetaOf(reference::clippedGamma(kStiffness, kMass, 0.05)), 1.0) << "overdamped";
  for (double zeta : {1.0 - 1e-7, 1.0, 1.0 + 1e-7}) {  // the critical band
    const double gamma = 2.0 * zeta * std::sqrt(kMass * kStiffness);
    const reference::OneContact ref = reference::integrateContact(kStiffness, kMass, gamma, 1.0, true);
    EXPECT_NEAR(clippedCollision(zeta).restitution, ref.restitution, 1e-6 * ref.restitution);
  }
  EXPECT_EQ(dampingRatioForRestitution(1.0), 0.0);
}

// unclippedDampingRatio is the textbook inverse: the gamma written in the reference, and an
// unclipped RK4 contact at that damping gives back e.
TEST(RestitutionModel, UnclippedDampingRatioIsTheTextbookInverse) {
  for (double e : {0.01, 0.1, 0.5, 0.9, 0.999}) {
    const double gamma = reference::textbookGamma(kStiffness, kMass, e);
    EXPECT_NEAR(unclippedDampingRatio(e), zetaOf(gamma), 1e-12 * zetaOf(gamma)) << "e = " << e;
    const double zeta_gamma = 2.0 * unclippedDampingRatio(e) * std::sqrt(kMass * kStiffness);
    const reference::OneContact ref = reference::integrateContact(kStiffness, kMass, zeta_gamma, 1.0, false);
    EXPECT_NEAR(ref.restitution, e, 1e-9 * e) << "e = " << e;
  }
}

// PHYSICS-NOTES.md, first table: the e measured with clipping when gamma is set from the
// textbook formula (3 decimals). Reference and engine must both round to it.
TEST(RestitutionModel, ClippedReboundAtTextbookDampingMatchesTheNotesTable) {
  const struct { double asked, measured; } table[] = {
      {0.10, 0.253}, {0.35, 0.434}, {0.50, 0.550}, {0.60, 0.632}, {0.90, 0.902}};
  for (const auto& row : table) {
    const double gamma = reference::textbookGamma(kStiffness, kMass, row.asked);
    const double ref = reference::integrateContact(kStiffness, kMass, gamma, 1.0, true).restitution;
    EXPECT_NEAR(ref, row.measured, 5e-4) << "e = " << row.asked;
    EXPECT_NEAR(clippedCollision(zetaOf(gamma)).restitution, row.measured, 5e-4) << "e = " << row.asked;
  }
}

// PHYSICS-NOTES.md, second table: gamma(clipped model) / gamma(textbook) (2 decimals) and
// J_el / J_n (3 decimals) at the damping that gives the asked e with clipping, within one
// unit of the last decimal: two entries are rounded the wrong way in the notes (the
// reference, which agrees with the engine to 1e-11 there, gives 1.1848 for 1.19 at e = 0.5 and
// 0.97547 for 0.976 at e = 0.6); the other ten are within half a unit.
TEST(RestitutionModel, DampingRatioAndElasticImpulseMatchTheNotesTable) {
  const struct { double e, gamma_ratio, elastic_share; } table[] = {
      {0.10, 2.10, 0.719}, {0.30, 1.39, 0.886}, {0.50, 1.19, 0.957},
      {0.60, 1.13, 0.976}, {0.70, 1.08, 0.988}, {0.90, 1.02, 0.999}};
  for (const auto& row : table) {
    const double textbook = reference::textbookGamma(kStiffness, kMass, row.e);
    const double gamma = reference::clippedGamma(kStiffness, kMass, row.e);
    const reference::OneContact ref = reference::integrateContact(kStiffness, kMass, gamma, 1.0, true);
    EXPECT_NEAR(gamma / textbook, row.gamma_ratio, 1e-2) << "e = " << row.e;
    EXPECT_NEAR(ref.elastic_impulse / ref.normal_impulse, row.elastic_share, 1e-3) << "e = " << row.e;
    const double zeta = dampingRatioForRestitution(row.e);
    EXPECT_NEAR(zeta / zetaOf(textbook), row.gamma_ratio, 1e-2) << "e = " << row.e;
    const ClippedCollision engine = clippedCollision(zeta);
    EXPECT_NEAR(engine.elastic_impulse / engine.total_impulse, row.elastic_share, 1e-3) << "e = " << row.e;
  }
}

}  // namespace
}  // namespace crater

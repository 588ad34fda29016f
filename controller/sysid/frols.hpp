#pragma once
// Structure selection by forward regression with orthogonal least squares (FROLS; Billings, "Nonlinear System
// Identification", 2013, §3.7; as SysIdentPy's FROLS): at each step every remaining candidate is orthogonalised
// (modified Gram–Schmidt) against the terms already chosen, and the one with the largest error-reduction ratio
//     ERR = (wᵀy)² / ((wᵀw)(yᵀy))
// is taken. The model size is the one that minimises the information criterion over the ordered terms,
//     AIC(n) = N ln(σ̂²_n) + 2n,     BIC(n) = N ln(σ̂²_n) + n ln N,     σ̂²_n = RSS_n / N,
// with RSS_n from a least-squares refit of the first n terms, or (criterion none) where 1 − ΣERR first drops
// below `err_tolerance`. The chosen terms are then refitted by least squares.
#include <cstddef>
#include <span>
#include <vector>

#include "controller/sysid/narx.hpp"

namespace stc::control {

enum class InformationCriterion { aic, bic, none };

struct FrolsOptions {
  std::size_t max_terms = 0;  ///< 0: up to every candidate
  InformationCriterion criterion = InformationCriterion::bic;
  double err_tolerance = 1e-6;  ///< with criterion none: stop when 1 − ΣERR < tolerance
};

struct FrolsStep {
  Term term;
  double err = 0.0;        ///< this term's error-reduction ratio
  double criterion = 0.0;  ///< the information criterion with the terms up to this one
};

struct FrolsResult {
  std::vector<FrolsStep> steps;  ///< every term ordered by selection (up to max_terms)
  std::size_t chosen = 0;        ///< how many of them the model keeps
  NarxFit fit;                   ///< the chosen terms refitted
};

FrolsResult frols(const std::vector<Term>& candidates, std::span<const IoRecord> data, const FrolsOptions& options = {});

}  // namespace stc::control

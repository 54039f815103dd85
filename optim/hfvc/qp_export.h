#pragma once
// Writes a QP (the force QPs of the HFVC problems, for `shelfplan bench-solvers`) as text.
// QPS (Maros–Meszaros conventions): objective ½xᵀPx + qᵀx + r with QUADOBJ holding the lower
// triangle of P, the objective row's RHS holding −r, every bound written explicitly (MPS would
// default to x ≥ 0), two-sided rows as G rows with a RANGES entry. QPS has no cones: a QP with
// second-order cones is refused (std::invalid_argument); export the pyramid model instead.
#include <optional>
#include <string>

#include "optim/quadratic_program.h"

namespace shelfplan {

std::string qp_to_qps(const QpData& qp);

// By the file name's extension: ".yaml"/".yml" → the project's YAML QP format (optim/qp_yaml.h,
// cones included, with the optional reference objective); ".qps" → QPS. Throws
// std::invalid_argument for another extension or cones in QPS.
std::string export_qp_text(const QpData& qp, const std::string& path,
                           const std::optional<double>& reference_objective = std::nullopt,
                           const std::string& description = "");
// Whether export_qp_text knows the extension of `path`.
bool is_qp_export_path(const std::string& path);

}  // namespace shelfplan

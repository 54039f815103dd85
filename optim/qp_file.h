#pragma once
// One entry point for every QP file kind: .qps/.QPS (optim/qps_reader.h) or .yaml/.yml
// (optim/qp_yaml.h), chosen by extension. Bad files throw InputError (file:line).
#include <string>

#include "optim/qp_yaml.h"

namespace shelfplan {

bool is_qp_file(const std::string& path);  // by extension
QpFile read_qp_file(const std::string& path);

}  // namespace shelfplan

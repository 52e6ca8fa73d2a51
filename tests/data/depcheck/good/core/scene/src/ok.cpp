// Fixture for the module dependency check: Eigen inside a .cpp is fine.
#include <Eigen/Core>
#include "tasp/common/diagnostics.hpp"

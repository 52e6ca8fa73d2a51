// Fixture for the module dependency check: no Eigen in a public header.
#include <Eigen/Core>

// Fixture for the module dependency check: no Qt under core/.
#include <QString>

/* tests/matrix/twice.c - the header included twice, with the implementation both times:
 * the include guard and the implementation's inner guard make the second one harmless. */
#define SEGREMIX_IMPLEMENTATION
#include "segremix.h"
#include "segremix.h"
#define SEGREMIX_IMPLEMENTATION_AGAIN
#include "segremix.h"

int main(void)
{
    double phi[3];
    return segremix_steady_state(3, 0.0, 0.5, phi) == SEGREMIX_OK && phi[0] == 1.0 && phi[2] == 0.0 ? 0 : 1;
}

/* The probe of simulate's probe_* columns on a flexible structure, shared by
 * the seed coupling (ld_tt.c) and the contact coupling's program path. */
#include "ld_error.h"
#include "ld_tt.h"

#include <math.h>

int ld_tt_probe_at(const ld_params *p, const ld_structure *s, size_t *node, double *x)
{
    double L = ld_structure_length(s), px = ld_params_num(p, "structure.probe_x");
    if (px < 0)
        px = L / 2;
    if (px > L)
        return ld_params_error(p, "structure.probe_x", "%g m is beyond the structure (length %g m)",
                               px, L);
    size_t best = 0;
    double bd = INFINITY;
    for (size_t k = 0; k < ld_structure_nnodes(s); k++)
        if (ld_structure_is_support(s, k) && fabs(ld_structure_node_x(s, k) - px) < bd) {
            bd = fabs(ld_structure_node_x(s, k) - px);
            best = k;
        }
    *node = best;
    *x = ld_structure_node_x(s, best);
    return LD_OK;
}

void ld_tt_probe_eval(const ld_structure *s, size_t nd, double px, const double *u,
                      const double *a, double *probe)
{
    for (int r = 0; r < 2; r++) {
        int rail = r ? LD_RAIL_LEFT : LD_RAIL_RIGHT;
        probe[0 + r] = ld_structure_rail(s, u, px, rail, LD_DIR_LATERAL, 0);
        probe[2 + r] = ld_structure_rail(s, u, px, rail, LD_DIR_VERTICAL, 0);
        probe[4 + r] = ld_structure_rail(s, a, px, rail, LD_DIR_LATERAL, 0);
        probe[6 + r] = ld_structure_rail(s, a, px, rail, LD_DIR_VERTICAL, 0);
        probe[8 + r] = ld_structure_support_disp(s, u, nd, rail, LD_DIR_LATERAL);
        probe[10 + r] = ld_structure_support_disp(s, u, nd, rail, LD_DIR_VERTICAL);
        probe[12 + r] = ld_structure_support_disp(s, a, nd, rail, LD_DIR_LATERAL);
        probe[14 + r] = ld_structure_support_disp(s, a, nd, rail, LD_DIR_VERTICAL);
        probe[16 + r] = ld_structure_pad_force(s, u, nd, rail, LD_DIR_LATERAL);
        probe[18 + r] = ld_structure_pad_force(s, u, nd, rail, LD_DIR_VERTICAL);
    }
}

/* The structure as a moving window (ld_structure.h, "Moving window"): the
 * origin and the renumbering of the unknowns for a shift by one period. */
#include "ld_structure_impl.h"
#include "ld_error.h"

size_t ld_structure_period_nodes(const ld_structure *s)
{
    return s->type == LD_STRUCT_SLAB ? s->nf * s->eps : s->eps;
}

double ld_structure_period(const ld_structure *s)
{
    return (double)ld_structure_period_nodes(s) * s->h;
}

double ld_structure_origin(const ld_structure *s)
{
    return s->x0;
}

void ld_structure_set_origin(ld_structure *s, double x0)
{
    s->x0 = x0;
}

/* from[dst + c] = src + c for the n unknowns of a group (src LD_NONE: fresh). */
static void group(size_t *from, size_t dst, size_t src, size_t n)
{
    if (dst == LD_NONE)
        return;
    for (size_t c = 0; c < n; c++)
        from[dst + c] = src == LD_NONE ? LD_NONE : src + c;
}

int ld_structure_window_map(const ld_structure *s, size_t *from)
{
    size_t P = ld_structure_period_nodes(s), nn = s->nnode;
    if (P >= nn)
        return ld_error(LD_EINPUT, "moving window: the structure (%g m) is not longer than "
                        "its period (%g m)", s->L, ld_structure_period(s));
    for (size_t i = 0; i < s->ndof; i++)
        from[i] = LD_NONE;
    for (size_t k = 0; k + P < nn; k++) {
        size_t o = k + P;
        group(from, s->rail0[k], s->rail0[o], 2 * RAIL_DOFS);
        group(from, s->sleeper0[k], s->sleeper0[o], SLEEPER_DOFS);
        if (s->type != LD_STRUCT_SLAB)
            continue;
        group(from, s->slab_in[k], s->slab_in[o], SLAB_DOFS);
        /* a slab starting at new node k (the first node, or a joint): the
         * old one at o, unless the old structure ends at o (the slab beyond
         * is the fresh one ahead) */
        if (s->slab_out[k] != s->slab_in[k])
            group(from, s->slab_out[k], k == 0 || o + 1 < nn ? s->slab_out[o] : LD_NONE,
                  SLAB_DOFS);
    }
    for (size_t i = 0; i < s->ndof; i++)
        if (s->fixed[i])
            from[i] = LD_NONE;
    return LD_OK;
}

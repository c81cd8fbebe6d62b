/* The moving track window (ld_tt_window.h). */
#include "ld_tt_window.h"
#include "ld_error.h"

#include <math.h>
#include <stdlib.h>

struct ld_ttw {
    ld_structure *s;
    size_t *from;
    size_t shifts;
    double k; /* origin = k periods (a whole number: no drift from repeated sums) */
};

int ld_ttw_alloc(ld_structure *s, ld_ttw **out)
{
    ld_ttw *w = calloc(1, sizeof *w);
    size_t n = ld_structure_ndof(s);
    *out = NULL;
    if (!w || !(w->from = malloc(n * sizeof *w->from))) {
        free(w);
        return ld_error(LD_ENOMEM, "moving window: out of memory (%zu unknowns)", n);
    }
    w->s = s;
    int rc = ld_structure_window_map(s, w->from);
    if (rc) {
        ld_ttw_free(w);
        return rc;
    }
    *out = w;
    return LD_OK;
}

void ld_ttw_free(ld_ttw *w)
{
    if (!w)
        return;
    free(w->from);
    free(w);
}

void ld_ttw_place(ld_ttw *w, double xc)
{
    double P = ld_structure_period(w->s), L = ld_structure_length(w->s);
    w->k = floor((xc - L / 2) / P + 0.5);
    ld_structure_set_origin(w->s, P * w->k);
    w->shifts = 0;
}

size_t ld_ttw_follow(ld_ttw *w, ld_so *so, double xc)
{
    double P = ld_structure_period(w->s), L = ld_structure_length(w->s);
    size_t n = 0;
    while (xc - (ld_structure_origin(w->s) + L / 2) >= P / 2) {
        ld_so_remap(so, w->from);
        w->k += 1;
        ld_structure_set_origin(w->s, P * w->k);
        n++;
    }
    w->shifts += n;
    return n;
}

size_t ld_ttw_shifts(const ld_ttw *w)
{
    return w->shifts;
}

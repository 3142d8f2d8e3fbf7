/*
** spl_kinds.h -- layer 1: the descriptors of the end kinds, the
** parameterisations and the extrapolations (spline.h: spl_end_info_of,
** spl_param_name, spl_extrap_name), and the questions the core asks of
** them. The tangent rules' table is in spl_rules.c, beside their
** functions. Not installed.
*/
#ifndef SPL_KINDS_H
#define SPL_KINDS_H

#include "spl_fp.h"

#include "spline.h"

/* 1 if end kind k carries d values (spl_end.value). */
int spl__end_has_value (spl_end_kind k);

/* 1 if end kind k closes the curve (periodic, anticyclic). */
int spl__end_closes (spl_end_kind k);

#endif

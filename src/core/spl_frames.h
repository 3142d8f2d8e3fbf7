/*
** spl_frames.h -- layer 8: frames as a stream, for what is built from
** them (spl_ribbon.c). Not installed.
*/
#ifndef SPL_FRAMES_H
#define SPL_FRAMES_H

#include "spl_block.h"

/* Receives frame i of a run. */
typedef void (*spl__frame_sink) (void *ud, size_t i, const spl_pose *f);

/* The options checked against s: dimension, exclusive and 3-D-only
** options, the roll spline's domain, the length table when the frames
** close and need_cum (cum may be NULL otherwise). */
spl_code spl__check_frame_opts (const spl_spline *s, const spl_frame_opts *o,
                                const double *cum, int need_cum,
                                spl_status *st);

/* spl_frames, each frame handed to sink in order instead of stored. */
spl_code spl__frames_run (const spl_spline *s, const double *cum,
                          const double *ts, size_t m,
                          const spl_frame_opts *o, spl__frame_sink sink,
                          void *ud, spl_status *st);

#endif

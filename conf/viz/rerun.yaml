# Live view in Rerun: spawn a viewer (needs a display), stream to a viewer already running (`rerun`), or save a .rrd.
# (No serve mode: Rerun's gRPC server binds every interface without authentication.)
type: rerun
mode: spawn          # spawn | connect | save
path: null           # save: default <pipeline.output_dir>/orca-<time>.rrd
url: rerun+http://127.0.0.1:9876/proxy   # connect: the viewer's address (tunnel it over SSH for another machine)
memory_limit: 75%    # spawn: the viewer's memory limit
jpeg_quality: 80
max_hz: 30
ghost: true          # draw the commanded target as a translucent second hand

# Every stream to an MCAP file (JSON + JSON Schema; open it in Foxglove).
type: mcap
path: null          # default: <pipeline.output_dir>/orca-<time>.mcap
chunk_size: 262144
flush_s: 0.2        # finish the chunk in progress this often: a killed run loses at most this (orca mcap recover)
compression: zstd
images: true

# Every stream to an MCAP file: a 3D hand, landmarks, cameras and joint plots in Foxglove
# (import docs/foxglove_layout.json), plus the pipeline's own streams for source=replay.
type: mcap
path: null          # default: <pipeline.output_dir>/orca-<time>.mcap
chunk_size: 262144
flush_s: 0.2        # finish the chunk in progress this often: a killed run loses at most this (orca mcap recover)
compression: zstd
images: true
format: foxglove    # foxglove: the SDK's schemas (+ orca JSON streams); json: the legacy all-JSON layout
image_format: jpeg  # jpeg | png (lossless, larger)
jpeg_quality: 85
max_pending: 4096   # values queued for the writer thread before dropping (counted in the run summary)

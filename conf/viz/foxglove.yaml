# Live view in Foxglove (the SDK's WebSocket server): open Foxglove, "Open connection", ws://127.0.0.1:8765,
# and import docs/foxglove_layout.json.  Loopback only (the protocol has no authentication: forward the port
# over SSH to view from another machine).
type: foxglove
host: 127.0.0.1
port: 8765           # 0 = any free port (printed at start)
image_format: jpeg   # jpeg | png
jpeg_quality: 80
max_hz: 30           # views per second at most; the newest value of each stream wins
ghost: true          # draw the commanded target as a translucent second hand

# Manus gloves through a ZeroMQ bridge: bridges/manus (typed v1 frame) or an existing Bidex SDKClient (CSV).
type: manus
protocol: orca         # orca | bidex
endpoint: null         # null = tcp://127.0.0.1:5570 (orca) / tcp://127.0.0.1:8000 (bidex)
hand: right
glove_ids: {}          # bidex: {right: "<serial>", left: "<serial>"} (lowercase hex)
bidex_layout: windows  # bidex: windows | linux (the SDK's raw-skeleton node order)
max_age_s: 0.2
max_message_bytes: 65536   # larger messages are dropped and counted (dropped_oversize); the stream goes on

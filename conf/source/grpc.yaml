# HandFrames from an operator's machine: there, run `orca publish source=webcam to=<this-host>:50051`.
type: grpc
host: 127.0.0.1        # 0.0.0.0 to accept the operator's machine over the network
port: 50051
token: null            # shared secret (required off loopback); the publisher passes the same token=
hand: right            # right | left | any
max_age_s: 0.25        # frames arriving later than this are dropped
link_timeout_s: 1.0
certfile: null         # PEM server certificate: serve TLS (the publisher passes ca=<CA or this cert>)
keyfile: null          # its key, if not inside certfile
client_ca: null        # PEM CA: also require client certificates it signed (publisher: certfile= keyfile=)

# Meta Quest hand tracking over WebXR: open the URL it prints (with its token) in the Quest Browser (`orca quest` sets up adb).
type: quest
host: 127.0.0.1        # 0.0.0.0 to accept Wi-Fi clients (then needs certfile, or insecure: true)
port: 8765
hand: right            # right | left
max_age_s: 0.1         # frames arriving later than this are dropped
max_rate_hz: 240       # messages beyond this rate are dropped (floods)
max_message_bytes: 65536
certfile: null         # PEM certificate for https/wss (Wi-Fi: WebXR needs a secure context off localhost)
keyfile: null
token: null            # session token (null = a fresh random one each start, printed in the URL)
insecure: false        # true: allow a non-loopback host without TLS (the token travels in clear text)
allowed_origins: []    # web origins besides the page's own that may open /ws
show_url: true         # print the URL and its QR code when the server listens

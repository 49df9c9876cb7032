"""``orca publish source=webcam to=ROBOT:50051``: stream HandFrames from this machine to a robot's pipeline."""

from __future__ import annotations

import typer


def register(app: typer.Typer) -> None:
    @app.command(context_settings={"allow_extra_args": True, "ignore_unknown_options": True})
    def publish(
        ctx: typer.Context,
        duration: float = typer.Option(None, "--duration", help="stop after this many seconds"),
        quiet: bool = typer.Option(False, "-q", "--quiet", help="no status line"),
    ) -> None:
        """Stream a source's HandFrames over gRPC: `orca publish source=webcam to=HOST:50051 [token=SECRET]`.

        The robot runs `orca run source=grpc source.host=0.0.0.0 source.token=SECRET ...`; with TLS there
        (source.certfile=) pass ca=CA.pem, and certfile= keyfile= for a client certificate. Other arguments are
        the source's overrides (e.g. source.camera=1 source.preview=true).
        """
        import sys

        from orca.api.publish import Publisher, make_source
        from orca.errors import OrcaError

        target, token, source, overrides = None, None, "webcam", []
        tls: dict[str, str] = {}
        for arg in ctx.args:
            key, sep, value = arg.partition("=")
            if not sep:
                raise OrcaError(f"'{arg}' is not key=value: e.g. orca publish source=webcam to=192.168.1.20:50051")
            if key == "to":
                target = value
            elif key == "token":
                token = value or None
            elif key == "source":
                source = value
            elif key in ("ca", "certfile", "keyfile"):
                tls[key] = value
            else:
                overrides.append(arg)
        if not target:
            raise OrcaError("where to? pass to=HOST:PORT (the robot running source=grpc), e.g. to=192.168.1.20:50051")
        bad = [o for o in overrides if not o.startswith("source.")]
        if bad:
            raise OrcaError(f"'{bad[0]}': orca publish takes only source.* overrides besides source=, to=, token=, "
                           f"ca=, certfile= and keyfile=")  # fmt: skip
        publisher = Publisher(make_source(source, overrides), target, token=token, **tls)

        def status(s: dict[str, float]) -> None:
            if not quiet:
                link = "connected" if s["connected"] else "connecting…"
                sys.stderr.write(f"\rorca publish → {target} | {link} | {s['fps']:5.1f} fps | sent {s['sent']:.0f}"
                                 f" | superseded {s['superseded']:.0f}\x1b[K")  # fmt: skip
                sys.stderr.flush()

        print(f"publishing source={source} to {target} (Ctrl-C stops)", file=sys.stderr)
        stats = publisher.run(duration_s=duration, on_status=status)
        if not quiet:
            sys.stderr.write("\n")
        print(f"published {stats['published']:.0f} frames, sent {stats['sent']:.0f}", file=sys.stderr)

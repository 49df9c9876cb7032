"""The Orcahand's sensing boards: tactile fingertips and joint encoders (codecs, serial link, clients, detection).

Variants (orca_core 0.12.0's bundled models): ``touch`` (fingertip sensors), ``joint`` (an absolute encoder in
every joint) and ``full`` (both).  :mod:`.protocol` is the pure codec shared with the emulator, :mod:`.link` the
serial I/O, :mod:`.tactile` and :mod:`.encoders` the clients, :mod:`.detect` finds which variant a hand is.
"""

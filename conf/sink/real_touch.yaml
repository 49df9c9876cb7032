# The real Orcahand with its sensing board: fingertip sensors (touch), joint encoders (joint) or both (full).
# Everything of sink=real, plus:
defaults:
  - real
  - _self_
type: real_touch
sensor_port: auto       # the sensing board's port; auto = ask every serial port but the motor bus
variant: auto           # auto | touch | joint | full (auto = the board's provisioned code, else probing)
closed_loop: true       # encoder hands: PI trim of the joint targets by the encoder error

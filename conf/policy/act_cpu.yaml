# A small ACT that trains on a laptop CPU in minutes (about 4x fewer transformer parameters than LeRobot's default;
# same ResNet18 backbone, from scratch). Use for smoke runs and the CPU-sized experiment, not for results.
type: act
pretrained_backbone_weights: null
dim_model: 128
n_heads: 4
dim_feedforward: 512
n_encoder_layers: 2
n_decoder_layers: 1
n_vae_encoder_layers: 2
chunk_size: 20
n_action_steps: 10      # re-plan every 1/3 s at 30 fps (half the chunk): closed-loop enough to track a demonstration
optimizer_lr: 0.0001
optimizer_lr_backbone: 0.0001

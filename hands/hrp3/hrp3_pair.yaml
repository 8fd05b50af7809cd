# The two HRP-3-like hands as one virtual gripper (paper section VI; docs/two-handed.md).
# The joined hand's frame H is the virtual wrist: +x from the left hand toward the right, +z the
# pair's approach (the fingers' direction), the hands on virtual prismatic joints along x with
# their palms facing each other. A preshape gives the width between the two hands' approach
# frames and each hand's joint values.
name: hrp3_pair
pair:
  left: hrp3_left.yaml
  right: hrp3_right.yaml
  forward: y              # the axis of each hand's approach frame that points along the pair's approach (its fingers)
  max_separation: 0.80    # m between the hands' approach-frame origins at slide value 0 (about a humanoid's reach across)
  min_separation: 0.02    # m; the slides stop here (the palms never pass each other)
preshapes: hrp3_pair_preshapes.yaml

# Preshapes of the HRP-3-like pair (hrp3_pair.yaml): the hands opposite each other, spread apart.
# width: m between the two hands' approach-frame origins (the palms' contact faces); each hand's
# actuated joints as in its own preshape files. The rule that chose the widths (written before any
# two-handed run, frozen with scenes 5 and 6): the object's narrower horizontal extent + 0.06 m, so
# that each palm starts 3 cm off the side it will press. The thumbs are tucked (flexed 1.5 rad
# in the palm's plane, toward the index finger) rather than stretched out sideways: chosen on the
# dev scenes (scenes/dev-two-handed, 5 runs each of 3 variants per object; docs/two-handed.md),
# where tucked thumbs gave 94.2 against 93.3 % (carton) and 82.5 against 51.2 % (jug). Radians.
hand: hrp3_pair.yaml
preshapes:
  carton:   # scene 5's carton (0.26 m across): flat hands, fingers slightly flexed, thumbs tucked
    width: 0.32
    left: {l_index_mcp: 0.2, l_index_pip: 0.2, l_middle_mcp: 0.2, l_middle_pip: 0.2, l_thumb_rot: 0.0, l_thumb_mcp: 1.5}
    right: {r_index_mcp: 0.2, r_index_pip: 0.2, r_middle_mcp: 0.2, r_middle_pip: 0.2, r_thumb_rot: 0.0, r_thumb_mcp: 1.5}
  jug:      # scene 6's jug (0.354 m across its body): fingers half flexed to follow the round side, thumbs tucked
    width: 0.42
    left: {l_index_mcp: 0.4, l_index_pip: 0.3, l_middle_mcp: 0.4, l_middle_pip: 0.3, l_thumb_rot: 0.0, l_thumb_mcp: 1.5}
    right: {r_index_mcp: 0.4, r_index_pip: 0.3, r_middle_mcp: 0.4, r_middle_pip: 0.3, r_thumb_rot: 0.0, r_thumb_mcp: 1.5}

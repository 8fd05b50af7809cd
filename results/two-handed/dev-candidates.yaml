hand: hrp3_pair.yaml
preshapes:
  carton_abducted:
    width: 0.32
    left: {l_index_mcp: 0.2, l_index_pip: 0.2, l_middle_mcp: 0.2, l_middle_pip: 0.2, l_thumb_rot: 0.0, l_thumb_mcp: 0.0}
    right: {r_index_mcp: 0.2, r_index_pip: 0.2, r_middle_mcp: 0.2, r_middle_pip: 0.2, r_thumb_rot: 0.0, r_thumb_mcp: 0.0}
  carton_tucked:
    width: 0.32
    left: {l_index_mcp: 0.2, l_index_pip: 0.2, l_middle_mcp: 0.2, l_middle_pip: 0.2, l_thumb_rot: 0.0, l_thumb_mcp: 1.5}
    right: {r_index_mcp: 0.2, r_index_pip: 0.2, r_middle_mcp: 0.2, r_middle_pip: 0.2, r_thumb_rot: 0.0, r_thumb_mcp: 1.5}
  jug_abducted:
    width: 0.42
    left: {l_index_mcp: 0.4, l_index_pip: 0.3, l_middle_mcp: 0.4, l_middle_pip: 0.3, l_thumb_rot: 0.0, l_thumb_mcp: 0.0}
    right: {r_index_mcp: 0.4, r_index_pip: 0.3, r_middle_mcp: 0.4, r_middle_pip: 0.3, r_thumb_rot: 0.0, r_thumb_mcp: 0.0}
  jug_tucked:
    width: 0.42
    left: {l_index_mcp: 0.4, l_index_pip: 0.3, l_middle_mcp: 0.4, l_middle_pip: 0.3, l_thumb_rot: 0.0, l_thumb_mcp: 1.5}
    right: {r_index_mcp: 0.4, r_index_pip: 0.3, r_middle_mcp: 0.4, r_middle_pip: 0.3, r_thumb_rot: 0.0, r_thumb_mcp: 1.5}

"""The joint sets the models predict: h36m-22 (of H3.6M's 32 joints) and cmu-25 (of CMU's 38).

Ignored joints are constant or share another joint's position; the evaluation fills each
ignored twin from its source joint (LearnTrajDep's `joint_to_ignore` / `joint_equal`). A model's
nodes are the used joints' x, y, z in joint order, 3 per joint.
"""
SETS = {
    "h36m": dict(joints=32, ignored=[0, 1, 6, 11, 16, 20, 23, 24, 28, 31],
                 twins=[(16, 13), (20, 19), (23, 22), (24, 13), (28, 27), (31, 30)]),
    "cmu": dict(joints=38, ignored=[0, 1, 2, 7, 8, 13, 16, 20, 29, 24, 27, 33, 36],
                twins=[(16, 15), (20, 15), (29, 15), (24, 23), (27, 23), (33, 32), (36, 32)]),
}
# mocast's joint-set names (meta.json "joint_set") → the dataset whose skeleton they index.
DATASET_OF_SET = {"h36m-22": "h36m", "cmu-25": "cmu"}
SET_OF_DATASET = {"h36m": "h36m-22", "cmu": "cmu-25"}


def used_joints(dataset):
    s = SETS[dataset]
    return [j for j in range(s["joints"]) if j not in s["ignored"]]


def node_count(dataset):
    return 3 * len(used_joints(dataset))


def used_nodes(positions, dataset):
    """[frames, joints, 3] → [frames, 3·used]."""
    return positions[:, used_joints(dataset), :].reshape(positions.shape[0], -1)


def fill_prediction(truth, future_used, dataset):
    """LTD's test: the prediction starts as the ground truth [T, J, 3], the used joints are
    overwritten with the model's [T, used, 3], and the ignored twins copy their source."""
    pred = truth.copy()
    pred[:, used_joints(dataset)] = future_used
    for ignored, twin in SETS[dataset]["twins"]:
        pred[:, ignored] = pred[:, twin]
    return pred


# Left-right partners by joint index, read off LearnTrajDep's parent tables (skeletons.py): the
# two legs and the two arm chains, in the same order on each side; the rest is the midline.
PARTNERS = {
    "h36m": [(1 + i, 6 + i) for i in range(5)] + [(16 + i, 24 + i) for i in range(8)],
    "cmu": [(1 + i, 7 + i) for i in range(6)] + [(20 + i, 29 + i) for i in range(9)],
}


def mirror_nodes(dataset):
    """Source node per node for the "mirror" training key (docs/models.md §4.1): mirrored node k
    takes node source[k]'s x, y, z with x negated (x is the lateral axis of both skeletons).
    Typed in here by index; mocast finds the partners by name (src/motion/node_mirror.h)."""
    partner = {j: j for j in range(SETS[dataset]["joints"])}
    for a, b in PARTNERS[dataset]:
        partner[a], partner[b] = b, a
    used = used_joints(dataset)
    return [used.index(partner[j]) for j in used]


def mirror(nodes, dataset):
    """[frames, 3·used] → the same motion mirrored left to right."""
    out = nodes.reshape(nodes.shape[0], -1, 3)[:, mirror_nodes(dataset), :].copy()
    out[:, :, 0] = -out[:, :, 0]
    return out.reshape(nodes.shape)

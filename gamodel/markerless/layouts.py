"""The keypoint layouts of the pose estimators (``--layout``): names in the detector's order.

Orders as OpenPose and AlphaPose write them (Pose2Sim's skeletons.py gives the same ids for the
keypoints its skeletons use; the eyes and ears it leaves out are at the detectors' own ids).
COCO_17 is the COCO keypoint order; BODY_25B and HALPE_26 start with it. BODY_25's mid-hip
(OpenPose's "MidHip", id 8) is named CHip as in Pose2Sim.
"""

from __future__ import annotations

from gamodel.errors import InputError

COCO_17 = ("Nose", "LEye", "REye", "LEar", "REar", "LShoulder", "RShoulder", "LElbow", "RElbow",
           "LWrist", "RWrist", "LHip", "RHip", "LKnee", "RKnee", "LAnkle", "RAnkle")
FEET = ("LBigToe", "LSmallToe", "LHeel", "RBigToe", "RSmallToe", "RHeel")
BODY_25B = COCO_17 + ("Neck", "Head") + FEET
HALPE_26 = COCO_17 + ("Head", "Neck", "Hip", "LBigToe", "RBigToe", "LSmallToe", "RSmallToe",
                      "LHeel", "RHeel")
BODY_25 = ("Nose", "Neck", "RShoulder", "RElbow", "RWrist", "LShoulder", "LElbow", "LWrist",
           "CHip", "RHip", "RKnee", "RAnkle", "LHip", "LKnee", "LAnkle", "REye", "LEye", "REar",
           "LEar") + FEET

LAYOUTS = {"body_25b": BODY_25B, "body_25": BODY_25, "coco_17": COCO_17, "halpe_26": HALPE_26}


def keypoint_names(layout: str) -> tuple:
    """The layout's keypoint names in the detector's order (``layout`` any case)."""
    key = str(layout).lower()
    if key not in LAYOUTS:
        raise InputError(f"must be one of {', '.join(LAYOUTS)} (got {layout!r})", key="--layout")
    return LAYOUTS[key]


def model_name(layout: str) -> str:
    """The packaged keypoint model of a layout (gamodel/models/<layout>.yaml)."""
    keypoint_names(layout)
    return str(layout).lower()


def mirror(name: str) -> str:
    """The other side's keypoint of a left/right name (LHip <-> RHip), else the name itself."""
    if len(name) > 1 and name[0] in "LR" and name[1].isupper():
        return ("R" if name[0] == "L" else "L") + name[1:]
    return name


def symmetric_pairs(names) -> list[tuple[int, int]]:
    """(left index, right index) of every left/right pair among ``names``."""
    index = {n: i for i, n in enumerate(names)}
    return [(i, index[mirror(n)]) for i, n in enumerate(names)
            if n[0] == "L" and mirror(n) != n and mirror(n) in index]


# the bones whose length report.json follows (Pose2Sim's skeleton edges, by name)
BONES = (("LHip", "LKnee"), ("LKnee", "LAnkle"), ("LAnkle", "LBigToe"), ("LAnkle", "LHeel"),
         ("LBigToe", "LSmallToe"), ("RHip", "RKnee"), ("RKnee", "RAnkle"), ("RAnkle", "RBigToe"),
         ("RAnkle", "RHeel"), ("RBigToe", "RSmallToe"), ("LHip", "RHip"),
         ("Neck", "Head"), ("Head", "Nose"), ("Neck", "Nose"), ("Neck", "LShoulder"),
         ("LShoulder", "LElbow"), ("LElbow", "LWrist"), ("Neck", "RShoulder"),
         ("RShoulder", "RElbow"), ("RElbow", "RWrist"), ("LShoulder", "RShoulder"))


def bones(names) -> list[tuple[str, str]]:
    """The BONES both of whose keypoints are among ``names``."""
    have = set(names)
    return [b for b in BONES if b[0] in have and b[1] in have]

"""``gamodel track``'s two kinds of input: unlabelled marker detections (``--detections``) or
the 2D keypoints of a pose estimator (``--keypoints`` with ``--layout``, gamodel.markerless),
and the calibration files it reads (TOML, Qualisys .qca.txt)."""

from __future__ import annotations

from gamodel.errors import InputError

KEYPOINT_LAYOUTS = ("body_25b", "body_25", "coco_17", "halpe_26")


def require_input_flags(parser) -> None:
    """Make ``parser`` (gamodel track's) require --model and --detections unless --keypoints is
    given, as argparse's own required flags (its error and exit status: the CLI's one line, the
    batch's InputError). argparse has no conditional requirement, so its parse is wrapped; the
    check is at parse time because gamodel batch checks a trial with pending files (a model
    another job fits) set to None, which a later check could not tell from a missing flag."""
    parse = parser.parse_known_args

    def parse_known_args(args=None, namespace=None):
        ns, extra = parse(args, namespace)
        if getattr(ns, "keypoints", None) is None:
            missing = [f"--{k}" for k in ("model", "detections") if getattr(ns, k, None) is None]
            if missing:
                parser.error("the following arguments are required: " + ", ".join(missing)
                             + " (or --keypoints with --layout)")
        return ns, extra

    parser.parse_known_args = parse_known_args


def check_input_kind(args) -> None:
    """Not both --detections and --keypoints; the layout --keypoints needs."""
    keypoints = getattr(args, "keypoints", None)
    if args.detections is not None and keypoints is not None:
        raise InputError("give one of --detections and --keypoints, not both", key="--keypoints")
    if keypoints is None:
        if getattr(args, "layout", None) is not None:
            raise InputError("works with --keypoints only", key="--layout")
        return
    if getattr(args, "layout", None) is None:
        raise InputError(f"is needed with --keypoints (one of {', '.join(KEYPOINT_LAYOUTS)})",
                         key="--layout")
    if not keypoints.exists():
        raise InputError("not found (a folder of camera folders or a CSV file)",
                         file=str(keypoints))


def load_cameras(path) -> list:
    """The calibration TOML, or a Qualisys .qca.txt (gamodel.markerless.qualisys, converted as
    Pose2Sim converts it)."""
    from gamodel.markerless import qualisys
    from gamodel.vision.camera import load_calibration

    return qualisys.read_qca(path) if qualisys.is_qca(path) else load_calibration(path)


def is_markerless(args) -> bool:
    return getattr(args, "keypoints", None) is not None


def model_arg(args) -> str:
    """--model, or with --keypoints and no --model the layout's keypoint model."""
    if args.model is None and is_markerless(args):
        from gamodel.markerless.layouts import model_name
        return model_name(args.layout)
    return args.model

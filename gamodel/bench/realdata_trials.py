"""The real-data benchmark's trials (gamodel.bench.realdata): which recording, which packaged
marker-set model, the evaluated window and the held-out subject-fit frames, the occluding limb
capsules and the tracker's marker-displacement setting per trial."""

from __future__ import annotations

from dataclasses import dataclass

LEG_CAPSULES = ("{s}FWT-{s}KNE:0.06,{s}KNE-{s}ANK:0.045,{s}HEE-{s}TOE:0.03")
# the same limbs for the Plug-in Gait labels, and the arms of both full-body sets (the arms are
# clutter there, but they pass in front of the legs in kicks, punches and serves)
PIG_LEG_CAPSULES = "{s}ASI-{s}KNE:0.06,{s}KNE-{s}ANK:0.045,{s}HEE-{s}TOE:0.03"
ARM_CAPSULES = "{s}SHO-{s}ELB:0.05,{s}ELB-{s}WRA:0.04"


def both_sides(*templates: str) -> str:
    """Capsule templates with ``{s}`` filled for the left then the right side, joined by commas."""
    return ",".join(tpl.format(s=s) for tpl in templates for s in "LR")


@dataclass(frozen=True)
class Trial:
    """A recording and the model that tracks it. frames: evaluated window (start, stop);
    fit_frames: (start, stop) labelled frames outside the window for the subject fit, or () for
    a two-fold split of the window (fit on one half, evaluate on the other, both ways);
    same_step: every n-th frame of the window for the old same-window fit (comparison only);
    soft_tissue: the tracker's marker-displacement std in metres (TrackerConfig motion.soft_tissue_sd,
    ``gamodel track --soft-tissue``; 0: off; its tau is realdata.SOFT_TISSUE_TAU)."""

    name: str
    file: str
    model: str
    frames: tuple
    fit_frames: tuple
    capsules: str
    up: str = "z"
    markers: tuple = ()  # (model name, recording label) pairs; () = model names are the labels
    notes: str = ""
    same_step: int = 15
    soft_tissue: float = 0.003


BTS_LABELS = {"SACR": "sacrum", "RASI": "r asis", "LASI": "l asis",
              **{f"{S}{k}": v.format(s=s, S=S) for S, s in (("R", "r"), ("L", "l")) for k, v in (
                  ("KNE", "{s} knee 1"), ("KNB", "{s} bar 1"), ("TTU", "{S}ATT"), ("SC1", "SC{S}1"),
                  ("SC2", "SC{S}2"), ("SHB", "{s} bar 2"), ("HEE", "{s} heel"), ("MET", "{s} met"))}}

TRIALS = (
    Trial("hdm05_walk", "mocap/HDM05_mm_01-02_03_locomotion.c3d", "hdm05_lower", (3240, 3990),
          (1880, 2150), ",".join(LEG_CAPSULES.format(s=s) for s in "LR"),
          notes="upright walking with a turn; subject fitted on the earlier upright walk "
                "(frames 1880-2150, before the crouched walk)", same_step=15),
    Trial("bts_walk", "mocap/BTS_gait_walk.c3d", "bts_davis_lower", (360, 600), (),
          "RASI-RKNE:0.06,RKNE-RSHB:0.045,RHEE-RMET:0.03,LASI-LKNE:0.06,LKNE-LSHB:0.045,"
          "LHEE-LMET:0.03", up="y", markers=tuple(BTS_LABELS.items()),
          notes="Y-up file; the window where the walkway's cameras saw the subject (gaps "
                "remain); two-fold", same_step=8),
    Trial("vicon_upper_limb", "mocap/ezc3d_Vicon_upperlimb.c3d", "vicon_upper_limb", (0, 580), (),
          "ACRO_tip-EPICl:0.045,EPICl-STYLr:0.035,STYLr-INDEX:0.025,T1-T10:0.06",
          notes="seated reaching; two-fold", same_step=20,
          # tracked markers 1-3 cm from 37 untracked ones: a displacement state lets a marker
          # slide onto a neighbour (docs/realdata.md), so this marker set tracks rigid
          soft_tissue=0.0),
)

# Not in the default table (run with main(extra=True) or python -m gamodel.bench.realdata --extra)
EXTRA_TRIALS = (
    # karate and tennis: one non-quick run takes far longer than the ~3 minutes a default trial
    # is held to (karate stopped unfinished after 13 CPU minutes, tennis after 9,
    # where hdm05_walk took 3.7 on the same loaded machine); and hdm05_lower's walking joint
    # limits bound the karate subject fit on the kicks (docs/realdata.md)
    Trial("tennis_serve", "mocap/ktk_tennis_serve.c3d", "plugin_gait_lower", (500, 1092),
          (0, 450), both_sides(PIG_LEG_CAPSULES, ARM_CAPSULES),
          notes="kineticstoolkit tennis serve, 50 Hz, Plug-in Gait: the last three serves (~550, "
                "700, 900); subject fitted on the first two (frames 0-450)", same_step=8),
    Trial("cmu_karate", "mocap/CMU_135_02_karate.c3d", "hdm05_lower", (1000, 1800), (2440, 3280),
          both_sides(LEG_CAPSULES, ARM_CAPSULES),
          notes="CMU 135_02 karate, 120 Hz: three kicks (right ~1120 and ~1360, left ~1720, toes "
                "up to 8 m/s) with punches; subject fitted on the later stepping and kicks "
                "(frames 2440-3280)", same_step=15),
    # 26 markers in tight 4-marker clusters make the association slow and fragile
    Trial("c3dorg_walk", "mocap/c3dorg_Sample01_Eb015pi_walk.c3d", "cluster_lower", (0, 450),
          (), "RTH1-RTH4:0.06,RSK1-RSK4:0.05,LTH1-LTH4:0.06,LSK1-LSK4:0.05",
          notes="c3d.org Sample01: 4-marker clusters per segment, 50 Hz; two-fold",
          soft_tissue=0.0),
)

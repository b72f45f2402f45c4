# Generated measurement model leg -- generated, do not edit.
# Source: leg (sha256 4c4f1b27046c685a9e2a477fa01abd7c7545640c3c02784964fbbcb221125bbc)
# Generator: gamodel codegen 0.2.0
# Regenerate with: gamodel generate leg
# Operation counts (Python kernels, after cse): markers 163, markers_jacobian 786, params_jacobian 146, joints 163
"""Generated measurement model: marker positions, joints, Jacobians and the measurement function H.

API: docs/architecture.md ("Generated module API"). Kernels are straight-line code from the
geometric-algebra rotor chain (gamodel.kinematics.chain) lowered to Euler-angle trig by codegen.
"""

from pathlib import Path as _Path

import numpy as _np

from gamodel.runtime import loader as _runtime

_INF = float("inf")

MODEL_NAME = 'leg'
SOURCE_SHA256 = '4c4f1b27046c685a9e2a477fa01abd7c7545640c3c02784964fbbcb221125bbc'
GENERATOR_VERSION = "0.2.0"
STATE_NAMES = ('a_x', 'a_y', 'a_z', 'a_heading', 'l_hip_x', 'l_hip_z', 'l_thigh_y', 'l_thigh_x', 'l_thigh_z', 'l_shank_angle', 'l_foot_angle', )
PARAM_NAMES = ('l_hip.length', 'l_thigh.length', 'l_shank.length', 'l_foot.length', )
DEFAULT_PARAMS = _np.array([0.09, 0.45, 0.43, 0.17], dtype=float)
MARKER_NAMES = ('l_hip', 'l_knee', 'l_ankle', 'l_toe', )
MARKER_SEGMENT = (0, 1, 2, 3, )
N_STATE = 11
N_PARAM = 4
N_MARKER = 4
N_SEGMENT = 4
SEGMENTS = (
    {"name": 'l_hip', "parent": 'a', "proximal": 0, "distal": 1, "radius": 0.06, "joint": 'swing', "states": (4, 6)},
    {"name": 'l_thigh', "parent": 'l_hip', "proximal": 1, "distal": 2, "radius": 0.07, "joint": 'ball', "states": (6, 9)},
    {"name": 'l_shank', "parent": 'l_thigh', "proximal": 2, "distal": 3, "radius": 0.05, "joint": 'hinge', "states": (9, 10)},
    {"name": 'l_foot', "parent": 'l_shank', "proximal": 3, "distal": 4, "radius": 0.04, "joint": 'hinge', "states": (10, 11)},
)
SEGMENT_ENDS = _np.array([[s["proximal"], s["distal"]] for s in SEGMENTS], dtype=int).reshape(-1, 2)
SEGMENT_RADII = _np.array([s["radius"] for s in SEGMENTS], dtype=float)
LIMITS = _np.array([
    [-_INF, _INF],
    [-_INF, _INF],
    [-_INF, _INF],
    [-_INF, _INF],
    [-0.5235987755982988, 0.5235987755982988],
    [-0.6108652381980153, 0.6108652381980153],
    [-2.0943951023931953, 0.6981317007977318],
    [-0.7853981633974483, 0.7853981633974483],
    [-1.0471975511965976, 1.0471975511965976],
    [0.0, 2.6179938779914944],
    [-0.8726646259971648, 0.8726646259971648],
], dtype=float).reshape(-1, 2)
# Gauge rows G (n_g, N_STATE): G q is held near 0 with std GAUGE_SIGMA rad (docs/models.md).
GAUGE = _np.array([[0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0], ], dtype=float).reshape(-1, N_STATE)
GAUGE_SIGMA = 0.03490658503988659
CAN_TURN = True  # False: the model can only face its YAML directions (+X)
PROCESS_NOISE = _np.array([1.0, 1.0, 1.0, 15.0, 15.0, 15.0, 40.0, 20.0, 20.0, 60.0, 60.0], dtype=float)
MEASUREMENT_NOISE_PX = 0.5
OP_COUNTS = { "markers": 163, "markers_jacobian": 786, "params_jacobian": 146, "joints": 163, }

# ---------------------------------------------------------------------------- kernels
# Each kernel writes its non-zero outputs into out (the flat layouts of gamodel.runtime.backend.Backend);
# q and p hold floats (one state) or numpy columns (a batch); c<k>, s<k> are cos, sin of q[k].


def _markers_0(q, p, out, cos, sin):  # 163 operations
    c3 = cos(q[3])
    s3 = sin(q[3])
    c4 = cos(q[4])
    s4 = sin(q[4])
    c5 = cos(q[5])
    s5 = sin(q[5])
    c6 = cos(q[6])
    s6 = sin(q[6])
    c7 = cos(q[7])
    s7 = sin(q[7])
    c8 = cos(q[8])
    s8 = sin(q[8])
    c9 = cos(q[9])
    s9 = sin(q[9])
    c10 = cos(q[10])
    s10 = sin(q[10])
    t0 = s5*s5
    t1 = -t0
    t2 = c5*c5*s4*s4
    t3 = 1.0 + c4*c5
    t4 = t3*t3
    t5 = t4 - t2
    t6 = t1 + t5
    t7 = 1.0/t3
    t8 = 0.5*t7
    t9 = s3*t8
    t10 = c3*s5
    t11 = -t10 - t6*t9
    t12 = p[0]*t11 + q[0]
    t13 = c3*t8
    t14 = s3*s5
    t15 = -t14
    t16 = t13*t6 + t15
    t17 = p[0]*t16 + q[1]
    t18 = c5*s4
    t19 = p[0]*t18 + q[2]
    t20 = t18*t7
    t21 = s3*t18 + t10*t20
    t22 = c6*c7
    t23 = t1 + t2 + t4
    t24 = t13*t23 + t15
    t25 = c7*s6
    t26 = t21*t22 + t24*t25 - s7*t11
    t27 = t12 - p[1]*t26
    t28 = t14*t20 - c3*t18
    t29 = t10 + t23*t9
    t30 = t22*t28 + t25*t29 - s7*t16
    t31 = t17 - p[1]*t30
    t32 = (t0 + t5)*t8
    t33 = s5*t20
    t34 = t22*t32 + t25*t33 - s7*t18
    t35 = t19 - p[1]*t34
    t36 = s7*s8
    t37 = c6*t36 - c8*s6
    t38 = c7*s8
    t39 = c6*c8 + s6*t36
    t40 = t11*t38 + t21*t37 + t24*t39
    t41 = c9*t26 + s9*t40
    t42 = t27 - p[2]*t41
    t43 = t16*t38 + t28*t37 + t29*t39
    t44 = c9*t30 + s9*t43
    t45 = t31 - p[2]*t44
    t46 = t18*t38 + t32*t37 + t33*t39
    t47 = c9*t34 + s9*t46
    t48 = t35 - p[2]*t47
    t49 = c9*t40 - s9*t26
    t50 = 0.8799890002062457*p[3]
    t51 = 0.47499406261132576*p[3]
    t52 = c9*t43 - s9*t30
    t53 = c9*t46 - s9*t34
    out[0] = t12
    out[1] = t17
    out[2] = t19
    out[3] = t27
    out[4] = t31
    out[5] = t35
    out[6] = t42
    out[7] = t45
    out[8] = t48
    out[9] = (c10*t49 - s10*t41)*t50 + t42 - (c10*t41 + s10*t49)*t51
    out[10] = (c10*t52 - s10*t44)*t50 + t45 - (c10*t44 + s10*t52)*t51
    out[11] = (c10*t53 - s10*t47)*t50 + t48 - (c10*t47 + s10*t53)*t51


def _markers_jacobian_0(q, p, out, cos, sin):  # 786 operations
    c3 = cos(q[3])
    s3 = sin(q[3])
    c4 = cos(q[4])
    s4 = sin(q[4])
    c5 = cos(q[5])
    s5 = sin(q[5])
    c6 = cos(q[6])
    s6 = sin(q[6])
    c7 = cos(q[7])
    s7 = sin(q[7])
    c8 = cos(q[8])
    s8 = sin(q[8])
    c9 = cos(q[9])
    s9 = sin(q[9])
    c10 = cos(q[10])
    s10 = sin(q[10])
    t0 = s4*s4
    t1 = c5*c5
    t2 = t0*t1
    t3 = -t2
    t4 = s5*s5
    t5 = c4*c5
    t6 = 1.0 + t5
    t7 = t6*t6
    t8 = t7 - t4
    t9 = t3 + t8
    t10 = 1.0/t6
    t11 = 0.5*t10
    t12 = s3*t11
    t13 = c3*s5
    t14 = -t13
    t15 = t14 - t12*t9
    t16 = p[0]*t15
    t17 = q[0] + t16
    t18 = c3*t11
    t19 = t18*t9
    t20 = s3*s5
    t21 = -t20
    t22 = t19 + t21
    t23 = p[0]*t22 + q[1]
    t24 = c5*s4
    t25 = p[0]*t24 + q[2]
    t26 = t10*t24
    t27 = s3*t24 + t13*t26
    t28 = c6*c7
    t29 = s7*t15
    t30 = t2 + t8
    t31 = t18*t30 + t21
    t32 = c7*s6
    t33 = t27*t28 + t31*t32 - t29
    t34 = -p[1]*t33
    t35 = t17 + t34
    t36 = c3*t24
    t37 = t20*t26
    t38 = t37 - t36
    t39 = s7*t22
    t40 = t12*t30
    t41 = t13 + t40
    t42 = c7*t41
    t43 = s6*t42 + t28*t38 - t39
    t44 = t23 - p[1]*t43
    t45 = s7*t24
    t46 = t3 + t4 + t7
    t47 = t11*t46
    t48 = c7*t24
    t49 = s5*t10
    t50 = t48*t49
    t51 = s6*t50 + t28*t47 - t45
    t52 = t25 - p[1]*t51
    t53 = c9*t33
    t54 = c6*s8
    t55 = c8*s6
    t56 = s7*t54 - t55
    t57 = c7*t15
    t58 = s6*s8
    t59 = s7*t58
    t60 = c6*c8
    t61 = t59 + t60
    t62 = s8*t57 + t27*t56 + t31*t61
    t63 = s9*t62
    t64 = t53 + t63
    t65 = -p[2]*t64
    t66 = t35 + t65
    t67 = c9*t43
    t68 = c7*t22
    t69 = s8*t68 + t38*t56 + t41*t61
    t70 = s9*t69
    t71 = t67 + t70
    t72 = t44 - p[2]*t71
    t73 = c9*t51
    t74 = t24*t49
    t75 = s8*t48 + t47*t56 + t61*t74
    t76 = s9*t75
    t77 = t73 + t76
    t78 = t52 - p[2]*t77
    t79 = c9*t62 - s9*t33
    t80 = c10*t79
    t81 = t80 - s10*t64
    t82 = 0.8799890002062457*p[3]
    t83 = c10*t64
    t84 = s10*t79
    t85 = 0.47499406261132576*p[3]
    t86 = t81*t82 - (t83 + t84)*t85
    t87 = c9*t69 - s9*t43
    t88 = c10*t87
    t89 = t88 - s10*t71
    t90 = c10*t71
    t91 = s10*t87
    t92 = c10*t77
    t93 = c9*t75 - s9*t51
    t94 = s10*t93
    t95 = c10*t93
    t96 = t95 - s10*t77
    t97 = t20 - t19
    t98 = p[0]*t97
    t99 = 0.5*t9
    t100 = 1.0/t7
    t101 = t100*t24
    t102 = s4*t1
    t103 = 2.0*c4*t102
    t104 = c5*t6
    t105 = -2.0*s4*t104
    t106 = (t105 - t103)*t11
    t107 = t101*t99 + t106
    t108 = p[0]*t107
    t109 = -s3*t108
    t110 = s5*t100
    t111 = c4*t110
    t112 = 2.0*s5
    t113 = c5*t112
    t114 = -t113
    t115 = t0*t113
    t116 = -c4*t112*t6
    t117 = t115 + t116
    t118 = (t114 + t117)*t11 + t111*t99
    t119 = c4*t4
    t120 = t10*t119
    t121 = (t119 - t104)*t10
    t122 = t121 - t120
    t123 = c3*t122 - s3*t118
    t124 = p[0]*t123
    t125 = c3*t108
    t126 = c3*t118 + s3*t122
    t127 = p[0]*t126
    t128 = t10*t2
    t129 = (t2 - c4*t104)*t10
    t130 = t128 - t129
    t131 = p[0]*t130
    t132 = s4*s5
    t133 = t132*t5
    t134 = t10*t133
    t135 = (t132*t6 + t133)*t10
    t136 = t134 - t135
    t137 = p[0]*t136
    t138 = t36 - t37
    t139 = t14 - t40
    t140 = t138*t28 + t139*t32 - s7*t97
    t141 = t98 - p[1]*t140
    t142 = s7*t107
    t143 = t129 - t128
    t144 = t110*t2 + t49*t5
    t145 = c3*t144 - s3*t143
    t146 = 0.5*t101
    t147 = (t103 + t105)*t11 + t146*t30
    t148 = t147*t32
    t149 = c3*t148 + s3*t142 + t145*t28
    t150 = t109 - p[1]*t149
    t151 = t135 - t134
    t152 = s4*t4
    t153 = (t102 - t152)*t10 + t100*t152*t5
    t154 = c3*t153 - s3*t151
    t155 = t120 - t121
    t156 = 0.5*t111
    t157 = (t114 + t116 - t115)*t11 + t156*t30
    t158 = c3*t157 - s3*t155
    t159 = t154*t28 + t158*t32 - s7*t123
    t160 = t124 - p[1]*t159
    t161 = t28*t31 - t27*t32
    t162 = -p[1]*t161
    t163 = c6*s7
    t164 = s6*s7
    t165 = -t163*t27 - t164*t31 - t57
    t166 = -p[1]*t165
    t167 = t16 + t34
    t168 = c3*t143 + s3*t144
    t169 = s3*t148 + t168*t28 - c3*t142
    t170 = t125 - p[1]*t169
    t171 = c3*t151 + s3*t153
    t172 = c3*t155 + s3*t157
    t173 = t171*t28 + t172*t32 - s7*t126
    t174 = t127 - p[1]*t173
    t175 = c6*t42 - t32*t38
    t176 = -p[1]*t175
    t177 = -t163*t38 - t164*t41 - t68
    t178 = -p[1]*t177
    t179 = t106 + t146*t46
    t180 = t144*t32 + t179*t28 - s7*t130
    t181 = t131 - p[1]*t180
    t182 = (t113 + t117)*t11 + t156*t46
    t183 = t153*t32 + t182*t28 - s7*t136
    t184 = t137 - p[1]*t183
    t185 = c6*t50 - t32*t47
    t186 = -p[1]*t185
    t187 = -t163*t47 - t164*t74 - t48
    t188 = -p[1]*t187
    t189 = c7*s8
    t190 = t138*t56 + t139*t61 + t189*t97
    t191 = c9*t140 + s9*t190
    t192 = t141 - p[2]*t191
    t193 = t107*t189
    t194 = t147*t61
    t195 = c3*t194 + t145*t56 - s3*t193
    t196 = c9*t149 + s9*t195
    t197 = t150 - p[2]*t196
    t198 = t123*t189 + t154*t56 + t158*t61
    t199 = c9*t159 + s9*t198
    t200 = t160 - p[2]*t199
    t201 = -t59 - t60
    t202 = t201*t27 + t31*t56
    t203 = c9*t161 + s9*t202
    t204 = t162 - p[2]*t203
    t205 = c7*t54
    t206 = c7*t31*t58 + t205*t27 - s8*t29
    t207 = c9*t165 + s9*t206
    t208 = t166 - p[2]*t207
    t209 = s7*t60 + t58
    t210 = s7*t55 - t54
    t211 = c8*t57 + t209*t27 + t210*t31
    t212 = p[2]*s9
    t213 = -t211*t212
    t214 = -p[2]*t79
    t215 = t167 + t65
    t216 = c3*t193 + s3*t194 + t168*t56
    t217 = c9*t169 + s9*t216
    t218 = t170 - p[2]*t217
    t219 = t126*t189 + t171*t56 + t172*t61
    t220 = c9*t173 + s9*t219
    t221 = t174 - p[2]*t220
    t222 = t201*t38 + t41*t56
    t223 = c9*t175 + s9*t222
    t224 = t176 - p[2]*t223
    t225 = t205*t38 + t42*t58 - s8*t39
    t226 = c9*t177 + s9*t225
    t227 = t178 - p[2]*t226
    t228 = c8*t68 + t209*t38 + t210*t41
    t229 = -t212*t228
    t230 = -p[2]*t87
    t231 = t130*t189 + t144*t61 + t179*t56
    t232 = c9*t180 + s9*t231
    t233 = t181 - p[2]*t232
    t234 = t136*t189 + t153*t61 + t182*t56
    t235 = c9*t183 + s9*t234
    t236 = t184 - p[2]*t235
    t237 = t201*t47 + t56*t74
    t238 = c9*t185 + s9*t237
    t239 = t186 - p[2]*t238
    t240 = t205*t47 + t50*t58 - s8*t45
    t241 = c9*t187 + s9*t240
    t242 = t188 - p[2]*t241
    t243 = c8*t48 + t209*t47 + t210*t74
    t244 = s9*t243
    t245 = -p[2]*t244
    t246 = -p[2]*t93
    t247 = c9*t190 - s9*t140
    t248 = c9*t195 - s9*t149
    t249 = c9*t198 - s9*t159
    t250 = c9*t202 - s9*t161
    t251 = c9*t206 - s9*t165
    t252 = c10*t211
    t253 = s10*t211
    t254 = -t53 - t63
    t255 = -t84
    t256 = c9*t216 - s9*t169
    t257 = c9*t219 - s9*t173
    t258 = c9*t222 - s9*t175
    t259 = c9*t225 - s9*t177
    t260 = s9*t228
    t261 = c9*t228
    t262 = -t67 - t70
    t263 = -t91
    t264 = c9*t231 - s9*t180
    t265 = c9*t234 - s9*t183
    t266 = c9*t237 - s9*t185
    t267 = c9*t240 - s9*t187
    t268 = c9*t243
    t269 = -t73 - t76
    t270 = -t94
    out[0] = t17
    out[1] = t23
    out[2] = t25
    out[3] = t35
    out[4] = t44
    out[5] = t52
    out[6] = t66
    out[7] = t72
    out[8] = t78
    out[9] = t66 + t86
    out[10] = t72 + t82*t89 - (t90 + t91)*t85
    out[11] = t78 + t82*t96 - (t92 + t94)*t85
    out[12] = 1.0
    out[15] = t98
    out[16] = t109
    out[17] = t124
    out[24] = 1.0
    out[26] = t16
    out[27] = t125
    out[28] = t127
    out[36] = 1.0
    out[38] = t131
    out[39] = t137
    out[45] = 1.0
    out[48] = t141
    out[49] = t150
    out[50] = t160
    out[51] = t162
    out[52] = t166
    out[57] = 1.0
    out[59] = t167
    out[60] = t170
    out[61] = t174
    out[62] = t176
    out[63] = t178
    out[69] = 1.0
    out[71] = t181
    out[72] = t184
    out[73] = t186
    out[74] = t188
    out[78] = 1.0
    out[81] = t192
    out[82] = t197
    out[83] = t200
    out[84] = t204
    out[85] = t208
    out[86] = t213
    out[87] = t214
    out[90] = 1.0
    out[92] = t215
    out[93] = t218
    out[94] = t221
    out[95] = t224
    out[96] = t227
    out[97] = t229
    out[98] = t230
    out[102] = 1.0
    out[104] = t233
    out[105] = t236
    out[106] = t239
    out[107] = t242
    out[108] = t245
    out[109] = t246
    out[111] = 1.0
    out[114] = (c10*t247 - s10*t191)*t82 + t192 - (c10*t191 + s10*t247)*t85
    out[115] = (c10*t248 - s10*t196)*t82 + t197 - (c10*t196 + s10*t248)*t85
    out[116] = (c10*t249 - s10*t199)*t82 + t200 - (c10*t199 + s10*t249)*t85
    out[117] = (c10*t250 - s10*t203)*t82 + t204 - (c10*t203 + s10*t250)*t85
    out[118] = (c10*t251 - s10*t207)*t82 + t208 - (c10*t207 + s10*t251)*t85
    out[119] = (c9*t252 - s9*t253)*t82 + t213 - (c9*t253 + s9*t252)*t85
    out[120] = (c10*t254 + t255)*t82 + t214 - (s10*t254 + t80)*t85
    out[121] = (t255 - t83)*t82 - t81*t85
    out[123] = 1.0
    out[125] = t215 + t86
    out[126] = (c10*t256 - s10*t217)*t82 + t218 - (c10*t217 + s10*t256)*t85
    out[127] = (c10*t257 - s10*t220)*t82 + t221 - (c10*t220 + s10*t257)*t85
    out[128] = (c10*t258 - s10*t223)*t82 + t224 - (c10*t223 + s10*t258)*t85
    out[129] = (c10*t259 - s10*t226)*t82 + t227 - (c10*t226 + s10*t259)*t85
    out[130] = (c10*t261 - s10*t260)*t82 + t229 - (c10*t260 + s10*t261)*t85
    out[131] = (c10*t262 + t263)*t82 + t230 - (s10*t262 + t88)*t85
    out[132] = (t263 - t90)*t82 - t85*t89
    out[135] = 1.0
    out[137] = (c10*t264 - s10*t232)*t82 + t233 - (c10*t232 + s10*t264)*t85
    out[138] = (c10*t265 - s10*t235)*t82 + t236 - (c10*t235 + s10*t265)*t85
    out[139] = (c10*t266 - s10*t238)*t82 + t239 - (c10*t238 + s10*t266)*t85
    out[140] = (c10*t267 - s10*t241)*t82 + t242 - (c10*t241 + s10*t267)*t85
    out[141] = (c10*t268 - s10*t244)*t82 + t245 - (c10*t244 + s10*t268)*t85
    out[142] = (c10*t269 + t270)*t82 + t246 - (s10*t269 + t95)*t85
    out[143] = (t270 - t92)*t82 - t85*t96


def _params_jacobian_0(q, p, out, cos, sin):  # 146 operations
    c3 = cos(q[3])
    s3 = sin(q[3])
    c4 = cos(q[4])
    s4 = sin(q[4])
    c5 = cos(q[5])
    s5 = sin(q[5])
    c6 = cos(q[6])
    s6 = sin(q[6])
    c7 = cos(q[7])
    s7 = sin(q[7])
    c8 = cos(q[8])
    s8 = sin(q[8])
    c9 = cos(q[9])
    s9 = sin(q[9])
    c10 = cos(q[10])
    s10 = sin(q[10])
    t0 = c5*c5*s4*s4
    t1 = -t0
    t2 = s5*s5
    t3 = 1.0 + c4*c5
    t4 = t3*t3
    t5 = t4 - t2
    t6 = t1 + t5
    t7 = 1.0/t3
    t8 = 0.5*t7
    t9 = s3*t8
    t10 = c3*s5
    t11 = -t10 - t6*t9
    t12 = c3*t8
    t13 = s3*s5
    t14 = -t13
    t15 = t12*t6 + t14
    t16 = c5*s4
    t17 = t16*t7
    t18 = s3*t16 + t10*t17
    t19 = c6*c7
    t20 = t0 + t5
    t21 = t12*t20 + t14
    t22 = c7*s6
    t23 = t18*t19 + t21*t22 - s7*t11
    t24 = -t23
    t25 = t13*t17 - c3*t16
    t26 = t10 + t20*t9
    t27 = t19*t25 + t22*t26 - s7*t15
    t28 = -t27
    t29 = (t1 + t2 + t4)*t8
    t30 = s5*t17
    t31 = t19*t29 + t22*t30 - s7*t16
    t32 = -t31
    t33 = s7*s8
    t34 = c6*t33 - c8*s6
    t35 = c7*s8
    t36 = c6*c8 + s6*t33
    t37 = t11*t35 + t18*t34 + t21*t36
    t38 = c9*t23 + s9*t37
    t39 = -t38
    t40 = t15*t35 + t25*t34 + t26*t36
    t41 = c9*t27 + s9*t40
    t42 = -t41
    t43 = t16*t35 + t29*t34 + t30*t36
    t44 = c9*t31 + s9*t43
    t45 = -t44
    t46 = c9*t37 - s9*t23
    t47 = c9*t40 - s9*t27
    t48 = c9*t43 - s9*t31
    out[0] = t11
    out[4] = t15
    out[8] = t16
    out[12] = t11
    out[13] = t24
    out[16] = t15
    out[17] = t28
    out[20] = t16
    out[21] = t32
    out[24] = t11
    out[25] = t24
    out[26] = t39
    out[28] = t15
    out[29] = t28
    out[30] = t42
    out[32] = t16
    out[33] = t32
    out[34] = t45
    out[36] = t11
    out[37] = t24
    out[38] = t39
    out[39] = 0.8799890002062457*(c10*t46 - s10*t38) - 0.47499406261132576*(c10*t38 + s10*t46)
    out[40] = t15
    out[41] = t28
    out[42] = t42
    out[43] = 0.8799890002062457*(c10*t47 - s10*t41) - 0.47499406261132576*(c10*t41 + s10*t47)
    out[44] = t16
    out[45] = t32
    out[46] = t45
    out[47] = 0.8799890002062457*(c10*t48 - s10*t44) - 0.47499406261132576*(c10*t44 + s10*t48)


def _joints_0(q, p, out, cos, sin):  # 163 operations
    c3 = cos(q[3])
    s3 = sin(q[3])
    c4 = cos(q[4])
    s4 = sin(q[4])
    c5 = cos(q[5])
    s5 = sin(q[5])
    c6 = cos(q[6])
    s6 = sin(q[6])
    c7 = cos(q[7])
    s7 = sin(q[7])
    c8 = cos(q[8])
    s8 = sin(q[8])
    c9 = cos(q[9])
    s9 = sin(q[9])
    c10 = cos(q[10])
    s10 = sin(q[10])
    t0 = s5*s5
    t1 = -t0
    t2 = c5*c5*s4*s4
    t3 = 1.0 + c4*c5
    t4 = t3*t3
    t5 = t4 - t2
    t6 = t1 + t5
    t7 = 1.0/t3
    t8 = 0.5*t7
    t9 = s3*t8
    t10 = c3*s5
    t11 = -t10 - t6*t9
    t12 = p[0]*t11 + q[0]
    t13 = c3*t8
    t14 = s3*s5
    t15 = -t14
    t16 = t13*t6 + t15
    t17 = p[0]*t16 + q[1]
    t18 = c5*s4
    t19 = p[0]*t18 + q[2]
    t20 = t18*t7
    t21 = s3*t18 + t10*t20
    t22 = c6*c7
    t23 = t1 + t2 + t4
    t24 = t13*t23 + t15
    t25 = c7*s6
    t26 = t21*t22 + t24*t25 - s7*t11
    t27 = t12 - p[1]*t26
    t28 = t14*t20 - c3*t18
    t29 = t10 + t23*t9
    t30 = t22*t28 + t25*t29 - s7*t16
    t31 = t17 - p[1]*t30
    t32 = (t0 + t5)*t8
    t33 = s5*t20
    t34 = t22*t32 + t25*t33 - s7*t18
    t35 = t19 - p[1]*t34
    t36 = s7*s8
    t37 = c6*t36 - c8*s6
    t38 = c7*s8
    t39 = c6*c8 + s6*t36
    t40 = t11*t38 + t21*t37 + t24*t39
    t41 = c9*t26 + s9*t40
    t42 = t27 - p[2]*t41
    t43 = t16*t38 + t28*t37 + t29*t39
    t44 = c9*t30 + s9*t43
    t45 = t31 - p[2]*t44
    t46 = t18*t38 + t32*t37 + t33*t39
    t47 = c9*t34 + s9*t46
    t48 = t35 - p[2]*t47
    t49 = c9*t40 - s9*t26
    t50 = 0.8799890002062457*p[3]
    t51 = 0.47499406261132576*p[3]
    t52 = c9*t43 - s9*t30
    t53 = c9*t46 - s9*t34
    out[0] = q[0]
    out[1] = q[1]
    out[2] = q[2]
    out[3] = t12
    out[4] = t17
    out[5] = t19
    out[6] = t27
    out[7] = t31
    out[8] = t35
    out[9] = t42
    out[10] = t45
    out[11] = t48
    out[12] = (c10*t49 - s10*t41)*t50 + t42 - (c10*t41 + s10*t49)*t51
    out[13] = (c10*t52 - s10*t44)*t50 + t45 - (c10*t44 + s10*t52)*t51
    out[14] = (c10*t53 - s10*t47)*t50 + t48 - (c10*t47 + s10*t53)*t51


_KERNELS = {
    "markers": (_markers_0, ),
    "markers_jacobian": (_markers_jacobian_0, ),
    "params_jacobian": (_params_jacobian_0, ),
    "joints": (_joints_0, ),
}

# ---------------------------------------------------------------------------- API
_PY = _runtime.PythonBackend(globals())


def markers(q, p=None):
    """Marker positions (N_MARKER, 3) m for state q (N_STATE,) and parameters p (N_PARAM,) or None."""
    return _PY.markers(q, p)


def markers_jacobian(q, p=None):
    """d markers / d q: (N_MARKER, 3, N_STATE)."""
    return _PY.markers_jacobian(q, p)


def params_jacobian(q, p=None):
    """d markers / d p: (N_MARKER, 3, N_PARAM)."""
    return _PY.params_jacobian(q, p)


def markers_batch(Q, p=None):
    """Marker positions (P, N_MARKER, 3) for states Q (P, N_STATE)."""
    return _PY.markers_batch(Q, p)


def markers_jacobian_batch(Q, p=None):
    """d markers / d q for each state: (P, N_MARKER, 3, N_STATE)."""
    return _PY.markers_jacobian_batch(Q, p)


def joints(q, p=None):
    """Joint points (N_SEGMENT + 1, 3) m: row 0 the origin, row i + 1 segment i's distal point."""
    return _PY.joints(q, p)


def joints_batch(Q, p=None):
    """Joint points (P, N_SEGMENT + 1, 3) m."""
    return _PY.joints_batch(Q, p)


def measure(q, cameras, pairs=None, p=None):
    """Pixels y (2K,) (u, v per (camera, marker) pair) and H = dy/dq (2K, N_STATE).

    cameras: list of gamodel.vision.camera.Camera or packed (M, 21); pairs: (K, 2) int or None (all, camera-major).
    """
    return _PY.measure(q, cameras, pairs, p)


def measure_batch(Q, cameras, pairs=None, p=None):
    """Pixels (P, 2K) for states Q (P, N_STATE), no Jacobian."""
    return _PY.measure_batch(Q, cameras, pairs, p)


def measure_jacobian_batch(Q, cameras, pairs=None, p=None):
    """Pixels Y (P, 2K) and H (P, 2K, N_STATE) for states Q (P, N_STATE)."""
    return _PY.measure_jacobian_batch(Q, cameras, pairs, p)


def __getattr__(name):
    if name == "c":  # compiled on first use from the .c file beside this one (cached by its hash)
        globals()["c"] = _runtime.c_backend(globals(), _Path(__file__).with_suffix(".c"))
        return globals()["c"]
    raise AttributeError(name)

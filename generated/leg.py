# Generated measurement model leg -- generated, do not edit.
# Source: leg (sha256 47b163f9a0934cfd41bca6d525f2740bc57bf15a53293646328047e2433ffd2c)
# Generator: gamodel codegen 0.2.0
# Regenerate with: gamodel generate leg
# Operation counts (Python kernels, after cse): markers 146, markers_jacobian 680, params_jacobian 130, joints 146
"""Generated measurement model: marker positions, joints, Jacobians and the measurement function H.

API: docs/architecture.md ("Generated module API"). Kernels are straight-line code from the
geometric-algebra rotor chain (gamodel.kinematics.chain) lowered to Euler-angle trig by codegen.
"""

from pathlib import Path as _Path

import numpy as _np

from gamodel.runtime import loader as _runtime

_INF = float("inf")

MODEL_NAME = 'leg'
SOURCE_SHA256 = '47b163f9a0934cfd41bca6d525f2740bc57bf15a53293646328047e2433ffd2c'
GENERATOR_VERSION = "0.2.0"
STATE_NAMES = ('a_x', 'a_y', 'a_z', 'l_hip_x', 'l_hip_z', 'l_thigh_y', 'l_thigh_x', 'l_thigh_z', 'l_shank_angle', 'l_foot_angle', )
PARAM_NAMES = ('l_hip.length', 'l_thigh.length', 'l_shank.length', 'l_foot.length', )
DEFAULT_PARAMS = _np.array([0.09, 0.45, 0.43, 0.17], dtype=float)
MARKER_NAMES = ('l_hip', 'l_knee', 'l_ankle', 'l_toe', )
MARKER_SEGMENT = (0, 1, 2, 3, )
N_STATE = 10
N_PARAM = 4
N_MARKER = 4
N_SEGMENT = 4
SEGMENTS = (
    {"name": 'l_hip', "parent": 'a', "proximal": 0, "distal": 1, "radius": 0.06},
    {"name": 'l_thigh', "parent": 'l_hip', "proximal": 1, "distal": 2, "radius": 0.07},
    {"name": 'l_shank', "parent": 'l_thigh', "proximal": 2, "distal": 3, "radius": 0.05},
    {"name": 'l_foot', "parent": 'l_shank', "proximal": 3, "distal": 4, "radius": 0.04},
)
SEGMENT_ENDS = _np.array([[s["proximal"], s["distal"]] for s in SEGMENTS], dtype=int).reshape(-1, 2)
SEGMENT_RADII = _np.array([s["radius"] for s in SEGMENTS], dtype=float)
LIMITS = _np.array([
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
PROCESS_NOISE = _np.array([1.0, 1.0, 1.0, 15.0, 15.0, 40.0, 20.0, 20.0, 60.0, 60.0], dtype=float)
MEASUREMENT_NOISE_PX = 0.5
OP_COUNTS = { "markers": 146, "markers_jacobian": 680, "params_jacobian": 130, "joints": 146, }

# ---------------------------------------------------------------------------- kernels
# Each kernel writes its non-zero outputs into out (the flat layouts of gamodel.runtime.backend.Backend);
# q and p hold floats (one state) or numpy columns (a batch); c<k>, s<k> are cos, sin of q[k].


def _markers_0(q, p, out, cos, sin):  # 146 operations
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
    t0 = q[0] - p[0]*s4
    t1 = s4*s4
    t2 = -t1
    t3 = c4*c4*s3*s3
    t4 = 1.0 + c3*c4
    t5 = t4*t4
    t6 = t5 - t3
    t7 = 1.0/t4
    t8 = 0.5*t7
    t9 = (t2 + t6)*t8
    t10 = p[0]*t9 + q[1]
    t11 = c4*s3
    t12 = p[0]*t11 + q[2]
    t13 = c6*s4
    t14 = t11*t7
    t15 = (t2 + t3 + t5)*t8
    t16 = c5*t13*t14 + c6*s5*t15 + s4*s6
    t17 = t0 - p[1]*t16
    t18 = c6*t11
    t19 = s5*t13
    t20 = t19 - c5*t18 - s6*t9
    t21 = t10 - p[1]*t20
    t22 = (t1 + t6)*t8
    t23 = c5*c6*t22 + t14*t19 - s6*t11
    t24 = t12 - p[1]*t23
    t25 = s6*s7
    t26 = c5*t25 - c7*s5
    t27 = t11*t26
    t28 = c5*c7 + s5*t25
    t29 = s4*t27*t7 + t15*t28 - s7*t13
    t30 = c8*t16 + s8*t29
    t31 = t17 - p[2]*t30
    t32 = s4*t28
    t33 = c6*s7*t9 + t32 - t27
    t34 = c8*t20 + s8*t33
    t35 = t21 - p[2]*t34
    t36 = s7*t18 + t14*t32 + t22*t26
    t37 = c8*t23 + s8*t36
    t38 = t24 - p[2]*t37
    t39 = c8*t29 - s8*t16
    t40 = 0.8799890002062457*p[3]
    t41 = 0.47499406261132576*p[3]
    t42 = c8*t33 - s8*t20
    t43 = c8*t36 - s8*t23
    out[0] = t0
    out[1] = t10
    out[2] = t12
    out[3] = t17
    out[4] = t21
    out[5] = t24
    out[6] = t31
    out[7] = t35
    out[8] = t38
    out[9] = (c9*t39 - s9*t30)*t40 + t31 - (c9*t30 + s9*t39)*t41
    out[10] = (c9*t42 - s9*t34)*t40 + t35 - (c9*t34 + s9*t42)*t41
    out[11] = (c9*t43 - s9*t37)*t40 + t38 - (c9*t37 + s9*t43)*t41


def _markers_jacobian_0(q, p, out, cos, sin):  # 680 operations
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
    t0 = q[0] - p[0]*s4
    t1 = s3*s3
    t2 = c4*c4
    t3 = t1*t2
    t4 = -t3
    t5 = s4*s4
    t6 = c3*c4
    t7 = 1.0 + t6
    t8 = t7*t7
    t9 = t8 - t5
    t10 = t4 + t9
    t11 = 1.0/t7
    t12 = 0.5*t11
    t13 = t10*t12
    t14 = p[0]*t13 + q[1]
    t15 = c4*s3
    t16 = p[0]*t15 + q[2]
    t17 = c6*s4
    t18 = c5*t17
    t19 = t11*t15
    t20 = t18*t19
    t21 = s4*s6
    t22 = c6*s5
    t23 = t3 + t9
    t24 = t12*t23
    t25 = t20 + t21 + t22*t24
    t26 = t0 - p[1]*t25
    t27 = c5*c6
    t28 = s6*t13
    t29 = s5*t17
    t30 = t29 - t15*t27 - t28
    t31 = t14 - p[1]*t30
    t32 = s6*t15
    t33 = t4 + t5 + t8
    t34 = t12*t33
    t35 = t19*t29
    t36 = t27*t34 + t35 - t32
    t37 = t16 - p[1]*t36
    t38 = c8*t25
    t39 = c5*s7
    t40 = c7*s5
    t41 = s6*t39 - t40
    t42 = s4*t41
    t43 = t19*t42
    t44 = s5*s7
    t45 = s6*t44
    t46 = c5*c7
    t47 = t45 + t46
    t48 = t24*t47 + t43 - s7*t17
    t49 = s8*t48
    t50 = t38 + t49
    t51 = t26 - p[2]*t50
    t52 = c8*t30
    t53 = c6*s7
    t54 = s4*t47
    t55 = t13*t53 + t54 - t15*t41
    t56 = s8*t55
    t57 = t52 + t56
    t58 = t31 - p[2]*t57
    t59 = c8*t36
    t60 = t15*t53 + t19*t54 + t34*t41
    t61 = s8*t60
    t62 = t59 + t61
    t63 = t37 - p[2]*t62
    t64 = c8*t48 - s8*t25
    t65 = c9*t64
    t66 = t65 - s9*t50
    t67 = 0.8799890002062457*p[3]
    t68 = c9*t50
    t69 = s9*t64
    t70 = 0.47499406261132576*p[3]
    t71 = c9*t57
    t72 = c8*t55 - s8*t30
    t73 = s9*t72
    t74 = c9*t72
    t75 = t74 - s9*t57
    t76 = c8*t60 - s8*t36
    t77 = c9*t76
    t78 = t77 - s9*t62
    t79 = c9*t62
    t80 = s9*t76
    t81 = c3*t5
    t82 = t11*t81
    t83 = c4*t7
    t84 = (t81 - t83)*t11
    t85 = t84 - t82
    t86 = p[0]*t85
    t87 = 1.0/t8
    t88 = t15*t87
    t89 = 0.5*t88
    t90 = s3*t2
    t91 = 2.0*c3*t90
    t92 = -2.0*s3*t83
    t93 = (t92 - t91)*t12
    t94 = t10*t89 + t93
    t95 = p[0]*t94
    t96 = s4*t87
    t97 = c3*t96
    t98 = 0.5*t97
    t99 = 2.0*s4
    t100 = c4*t99
    t101 = t1*t100
    t102 = -c3*t7*t99
    t103 = t102 - t100
    t104 = (t101 + t103)*t12 + t10*t98
    t105 = p[0]*t104
    t106 = t11*t3
    t107 = (t3 - c3*t83)*t11
    t108 = t106 - t107
    t109 = p[0]*t108
    t110 = s3*s4
    t111 = t110*t6
    t112 = t11*t111
    t113 = (t110*t7 + t111)*t11
    t114 = t112 - t113
    t115 = p[0]*t114
    t116 = s4*t11
    t117 = t116*t6 + t3*t96
    t118 = (t91 + t92)*t12 + t23*t89
    t119 = t117*t27 + t118*t22
    t120 = -p[1]*t119
    t121 = s3*t5
    t122 = (t90 - t121)*t11 + t121*t6*t87
    t123 = (t103 - t101)*t12 + t23*t98
    t124 = t122*t27 + t123*t22 - s6*t85
    t125 = t86 - p[1]*t124
    t126 = t24*t27 - t35
    t127 = -p[1]*t126
    t128 = t17 - c5*t19*t21 - s5*s6*t24
    t129 = -p[1]*t128
    t130 = t107 - t106
    t131 = t130*t27 - s6*t94
    t132 = t95 - p[1]*t131
    t133 = t113 - t112
    t134 = t82 - t84
    t135 = t133*t27 + t134*t22 - s6*t104
    t136 = t105 - p[1]*t135
    t137 = c6*t15
    t138 = s5*t137 + t18
    t139 = -p[1]*t138
    t140 = c6*t13
    t141 = s5*t21
    t142 = c5*t32 - t140 - t141
    t143 = -p[1]*t142
    t144 = 0.5*t33
    t145 = t144*t88 + t93
    t146 = t117*t22 + t145*t27 - s6*t108
    t147 = t109 - p[1]*t146
    t148 = (t100 + t101 + t102)*t12 + t144*t97
    t149 = t122*t22 + t148*t27 - s6*t114
    t150 = t115 - p[1]*t149
    t151 = t20 - t22*t34
    t152 = -p[1]*t151
    t153 = -c5*s6*t34 - t137 - t141*t19
    t154 = -p[1]*t153
    t155 = t117*t41 + t118*t47
    t156 = c8*t119 + s8*t155
    t157 = t120 - p[2]*t156
    t158 = t122*t41 + t123*t47 + t53*t85
    t159 = c8*t124 + s8*t158
    t160 = t125 - p[2]*t159
    t161 = -t45 - t46
    t162 = t15*t161
    t163 = t116*t162 + t24*t41
    t164 = c8*t126 + s8*t163
    t165 = t127 - p[2]*t164
    t166 = c6*t24*t44 + s7*t21 + t17*t19*t39
    t167 = c8*t128 + s8*t166
    t168 = t129 - p[2]*t167
    t169 = s6*t46 + t44
    t170 = t15*t169
    t171 = s6*t40 - t39
    t172 = t116*t170 + t171*t24 - c7*t17
    t173 = s8*t172
    t174 = -p[2]*t173
    t175 = -p[2]*t64
    t176 = t130*t41 + t53*t94
    t177 = c8*t131 + s8*t176
    t178 = t132 - p[2]*t177
    t179 = t104*t53 + t133*t41 + t134*t47
    t180 = c8*t135 + s8*t179
    t181 = t136 - p[2]*t180
    t182 = t42 - t162
    t183 = c8*t138 + s8*t182
    t184 = t139 - p[2]*t183
    t185 = t17*t44
    t186 = t185 - s7*t28 - t137*t39
    t187 = c8*t142 + s8*t186
    t188 = t143 - p[2]*t187
    t189 = s4*t171
    t190 = c7*t140 + t189 - t170
    t191 = s8*t190
    t192 = -p[2]*t191
    t193 = -p[2]*t72
    t194 = t108*t53 + t117*t47 + t145*t41
    t195 = c8*t146 + s8*t194
    t196 = t147 - p[2]*t195
    t197 = t114*t53 + t122*t47 + t148*t41
    t198 = c8*t149 + s8*t197
    t199 = t150 - p[2]*t198
    t200 = t161*t34 + t43
    t201 = c8*t151 + s8*t200
    t202 = t152 - p[2]*t201
    t203 = c6*t34*t39 + t185*t19 - s7*t32
    t204 = c8*t153 + s8*t203
    t205 = t154 - p[2]*t204
    t206 = c7*t137 + t169*t34 + t189*t19
    t207 = s8*t206
    t208 = -p[2]*t207
    t209 = -p[2]*t76
    t210 = c8*t155 - s8*t119
    t211 = c8*t158 - s8*t124
    t212 = c8*t163 - s8*t126
    t213 = c8*t166 - s8*t128
    t214 = c8*t172
    t215 = -t38 - t49
    t216 = -t69
    t217 = c8*t176 - s8*t131
    t218 = c8*t179 - s8*t135
    t219 = c8*t182 - s8*t138
    t220 = c8*t186 - s8*t142
    t221 = c8*t190
    t222 = -t52 - t56
    t223 = -t73
    t224 = c8*t194 - s8*t146
    t225 = c8*t197 - s8*t149
    t226 = c8*t200 - s8*t151
    t227 = c8*t203 - s8*t153
    t228 = c8*t206
    t229 = -t59 - t61
    t230 = -t80
    out[0] = t0
    out[1] = t14
    out[2] = t16
    out[3] = t26
    out[4] = t31
    out[5] = t37
    out[6] = t51
    out[7] = t58
    out[8] = t63
    out[9] = t51 + t66*t67 - (t68 + t69)*t70
    out[10] = t58 + t67*t75 - (t71 + t73)*t70
    out[11] = t63 + t67*t78 - (t79 + t80)*t70
    out[12] = 1.0
    out[16] = t86
    out[23] = 1.0
    out[25] = t95
    out[26] = t105
    out[34] = 1.0
    out[35] = t109
    out[36] = t115
    out[42] = 1.0
    out[45] = t120
    out[46] = t125
    out[47] = t127
    out[48] = t129
    out[53] = 1.0
    out[55] = t132
    out[56] = t136
    out[57] = t139
    out[58] = t143
    out[64] = 1.0
    out[65] = t147
    out[66] = t150
    out[67] = t152
    out[68] = t154
    out[72] = 1.0
    out[75] = t157
    out[76] = t160
    out[77] = t165
    out[78] = t168
    out[79] = t174
    out[80] = t175
    out[83] = 1.0
    out[85] = t178
    out[86] = t181
    out[87] = t184
    out[88] = t188
    out[89] = t192
    out[90] = t193
    out[94] = 1.0
    out[95] = t196
    out[96] = t199
    out[97] = t202
    out[98] = t205
    out[99] = t208
    out[100] = t209
    out[102] = 1.0
    out[105] = (c9*t210 - s9*t156)*t67 + t157 - (c9*t156 + s9*t210)*t70
    out[106] = (c9*t211 - s9*t159)*t67 + t160 - (c9*t159 + s9*t211)*t70
    out[107] = (c9*t212 - s9*t164)*t67 + t165 - (c9*t164 + s9*t212)*t70
    out[108] = (c9*t213 - s9*t167)*t67 + t168 - (c9*t167 + s9*t213)*t70
    out[109] = (c9*t214 - s9*t173)*t67 + t174 - (c9*t173 + s9*t214)*t70
    out[110] = (c9*t215 + t216)*t67 + t175 - (s9*t215 + t65)*t70
    out[111] = (t216 - t68)*t67 - t66*t70
    out[113] = 1.0
    out[115] = (c9*t217 - s9*t177)*t67 + t178 - (c9*t177 + s9*t217)*t70
    out[116] = (c9*t218 - s9*t180)*t67 + t181 - (c9*t180 + s9*t218)*t70
    out[117] = (c9*t219 - s9*t183)*t67 + t184 - (c9*t183 + s9*t219)*t70
    out[118] = (c9*t220 - s9*t187)*t67 + t188 - (c9*t187 + s9*t220)*t70
    out[119] = (c9*t221 - s9*t191)*t67 + t192 - (c9*t191 + s9*t221)*t70
    out[120] = (c9*t222 + t223)*t67 + t193 - (s9*t222 + t74)*t70
    out[121] = (t223 - t71)*t67 - t70*t75
    out[124] = 1.0
    out[125] = (c9*t224 - s9*t195)*t67 + t196 - (c9*t195 + s9*t224)*t70
    out[126] = (c9*t225 - s9*t198)*t67 + t199 - (c9*t198 + s9*t225)*t70
    out[127] = (c9*t226 - s9*t201)*t67 + t202 - (c9*t201 + s9*t226)*t70
    out[128] = (c9*t227 - s9*t204)*t67 + t205 - (c9*t204 + s9*t227)*t70
    out[129] = (c9*t228 - s9*t207)*t67 + t208 - (c9*t207 + s9*t228)*t70
    out[130] = (c9*t229 + t230)*t67 + t209 - (s9*t229 + t77)*t70
    out[131] = (t230 - t79)*t67 - t70*t78


def _params_jacobian_0(q, p, out, cos, sin):  # 130 operations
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
    t0 = -s4
    t1 = c4*c4*s3*s3
    t2 = -t1
    t3 = s4*s4
    t4 = 1.0 + c3*c4
    t5 = t4*t4
    t6 = t5 - t3
    t7 = 1.0/t4
    t8 = 0.5*t7
    t9 = (t2 + t6)*t8
    t10 = c4*s3
    t11 = c6*s4
    t12 = t10*t7
    t13 = (t1 + t6)*t8
    t14 = c5*t11*t12 + c6*s5*t13 + s4*s6
    t15 = -t14
    t16 = c6*t10
    t17 = s5*t11
    t18 = t17 - c5*t16 - s6*t9
    t19 = -t18
    t20 = (t2 + t3 + t5)*t8
    t21 = c5*c6*t20 + t12*t17 - s6*t10
    t22 = -t21
    t23 = s6*s7
    t24 = c5*t23 - c7*s5
    t25 = t10*t24
    t26 = c5*c7 + s5*t23
    t27 = s4*t25*t7 + t13*t26 - s7*t11
    t28 = c8*t14 + s8*t27
    t29 = -t28
    t30 = s4*t26
    t31 = c6*s7*t9 + t30 - t25
    t32 = c8*t18 + s8*t31
    t33 = -t32
    t34 = s7*t16 + t12*t30 + t20*t24
    t35 = c8*t21 + s8*t34
    t36 = -t35
    t37 = c8*t27 - s8*t14
    t38 = c8*t31 - s8*t18
    t39 = c8*t34 - s8*t21
    out[0] = t0
    out[4] = t9
    out[8] = t10
    out[12] = t0
    out[13] = t15
    out[16] = t9
    out[17] = t19
    out[20] = t10
    out[21] = t22
    out[24] = t0
    out[25] = t15
    out[26] = t29
    out[28] = t9
    out[29] = t19
    out[30] = t33
    out[32] = t10
    out[33] = t22
    out[34] = t36
    out[36] = t0
    out[37] = t15
    out[38] = t29
    out[39] = 0.8799890002062457*(c9*t37 - s9*t28) - 0.47499406261132576*(c9*t28 + s9*t37)
    out[40] = t9
    out[41] = t19
    out[42] = t33
    out[43] = 0.8799890002062457*(c9*t38 - s9*t32) - 0.47499406261132576*(c9*t32 + s9*t38)
    out[44] = t10
    out[45] = t22
    out[46] = t36
    out[47] = 0.8799890002062457*(c9*t39 - s9*t35) - 0.47499406261132576*(c9*t35 + s9*t39)


def _joints_0(q, p, out, cos, sin):  # 146 operations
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
    t0 = q[0] - p[0]*s4
    t1 = s4*s4
    t2 = -t1
    t3 = c4*c4*s3*s3
    t4 = 1.0 + c3*c4
    t5 = t4*t4
    t6 = t5 - t3
    t7 = 1.0/t4
    t8 = 0.5*t7
    t9 = (t2 + t6)*t8
    t10 = p[0]*t9 + q[1]
    t11 = c4*s3
    t12 = p[0]*t11 + q[2]
    t13 = c6*s4
    t14 = t11*t7
    t15 = (t2 + t3 + t5)*t8
    t16 = c5*t13*t14 + c6*s5*t15 + s4*s6
    t17 = t0 - p[1]*t16
    t18 = c6*t11
    t19 = s5*t13
    t20 = t19 - c5*t18 - s6*t9
    t21 = t10 - p[1]*t20
    t22 = (t1 + t6)*t8
    t23 = c5*c6*t22 + t14*t19 - s6*t11
    t24 = t12 - p[1]*t23
    t25 = s6*s7
    t26 = c5*t25 - c7*s5
    t27 = t11*t26
    t28 = c5*c7 + s5*t25
    t29 = s4*t27*t7 + t15*t28 - s7*t13
    t30 = c8*t16 + s8*t29
    t31 = t17 - p[2]*t30
    t32 = s4*t28
    t33 = c6*s7*t9 + t32 - t27
    t34 = c8*t20 + s8*t33
    t35 = t21 - p[2]*t34
    t36 = s7*t18 + t14*t32 + t22*t26
    t37 = c8*t23 + s8*t36
    t38 = t24 - p[2]*t37
    t39 = c8*t29 - s8*t16
    t40 = 0.8799890002062457*p[3]
    t41 = 0.47499406261132576*p[3]
    t42 = c8*t33 - s8*t20
    t43 = c8*t36 - s8*t23
    out[0] = q[0]
    out[1] = q[1]
    out[2] = q[2]
    out[3] = t0
    out[4] = t10
    out[5] = t12
    out[6] = t17
    out[7] = t21
    out[8] = t24
    out[9] = t31
    out[10] = t35
    out[11] = t38
    out[12] = (c9*t39 - s9*t30)*t40 + t31 - (c9*t30 + s9*t39)*t41
    out[13] = (c9*t42 - s9*t34)*t40 + t35 - (c9*t34 + s9*t42)*t41
    out[14] = (c9*t43 - s9*t37)*t40 + t38 - (c9*t37 + s9*t43)*t41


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

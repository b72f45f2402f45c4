/* Generated measurement model leg -- generated, do not edit.
 * Source: leg (sha256 47b163f9a0934cfd41bca6d525f2740bc57bf15a53293646328047e2433ffd2c)
 * Generator: gamodel codegen 0.2.0
 * Regenerate with: gamodel generate leg
 * Operation counts (C kernels, after cse): markers 146, markers_jacobian 680, params_jacobian 130, joints 146
 * Measurement (gam_measure_all, 1 / 2 / 3 cameras): 1402 / 2124 / 2846 operations
 * (markers_jacobian + 134 per projection with its Jacobian + the chain rule per marker).
 *
 * Layouts (row-major, per state): markers (N_MARKER, 3); markers_jacobian: positions (N_MARKER, 3)
 * then d/dq (N_MARKER, 3, N_STATE); params_jacobian (N_MARKER, 3, N_PARAM); joints (N_SEGMENT + 1, 3).
 * Cameras: packed rows fx, fy, cx, cy, k1, k2, p1, p2, k3, R (9, row-major), t (3).
 */
#include <math.h>
#include <string.h>

#define NS 10
#define NP 4
#define NM 4
#define NJ 15
#define N_MJ 132
#define N_PJ 48

static const char model_name[] = "leg";

/* 146 operations */
static void k_markers_0(const double *restrict q, const double *restrict p, double *restrict out)
{
    const double c3 = cos(q[3]);
    const double s3 = sin(q[3]);
    const double c4 = cos(q[4]);
    const double s4 = sin(q[4]);
    const double c5 = cos(q[5]);
    const double s5 = sin(q[5]);
    const double c6 = cos(q[6]);
    const double s6 = sin(q[6]);
    const double c7 = cos(q[7]);
    const double s7 = sin(q[7]);
    const double c8 = cos(q[8]);
    const double s8 = sin(q[8]);
    const double c9 = cos(q[9]);
    const double s9 = sin(q[9]);
    const double t0 = q[0] - p[0]*s4;
    const double t1 = s4*s4;
    const double t2 = -t1;
    const double t3 = c4*c4*s3*s3;
    const double t4 = 1.0 + c3*c4;
    const double t5 = t4*t4;
    const double t6 = t5 - t3;
    const double t7 = 1.0/t4;
    const double t8 = 0.5*t7;
    const double t9 = (t2 + t6)*t8;
    const double t10 = p[0]*t9 + q[1];
    const double t11 = c4*s3;
    const double t12 = p[0]*t11 + q[2];
    const double t13 = c6*s4;
    const double t14 = t11*t7;
    const double t15 = (t2 + t3 + t5)*t8;
    const double t16 = c5*t13*t14 + c6*s5*t15 + s4*s6;
    const double t17 = t0 - p[1]*t16;
    const double t18 = c6*t11;
    const double t19 = s5*t13;
    const double t20 = t19 - c5*t18 - s6*t9;
    const double t21 = t10 - p[1]*t20;
    const double t22 = (t1 + t6)*t8;
    const double t23 = c5*c6*t22 + t14*t19 - s6*t11;
    const double t24 = t12 - p[1]*t23;
    const double t25 = s6*s7;
    const double t26 = c5*t25 - c7*s5;
    const double t27 = t11*t26;
    const double t28 = c5*c7 + s5*t25;
    const double t29 = s4*t27*t7 + t15*t28 - s7*t13;
    const double t30 = c8*t16 + s8*t29;
    const double t31 = t17 - p[2]*t30;
    const double t32 = s4*t28;
    const double t33 = c6*s7*t9 + t32 - t27;
    const double t34 = c8*t20 + s8*t33;
    const double t35 = t21 - p[2]*t34;
    const double t36 = s7*t18 + t14*t32 + t22*t26;
    const double t37 = c8*t23 + s8*t36;
    const double t38 = t24 - p[2]*t37;
    const double t39 = c8*t29 - s8*t16;
    const double t40 = 0.8799890002062457*p[3];
    const double t41 = 0.47499406261132576*p[3];
    const double t42 = c8*t33 - s8*t20;
    const double t43 = c8*t36 - s8*t23;
    out[0] = t0;
    out[1] = t10;
    out[2] = t12;
    out[3] = t17;
    out[4] = t21;
    out[5] = t24;
    out[6] = t31;
    out[7] = t35;
    out[8] = t38;
    out[9] = (c9*t39 - s9*t30)*t40 + t31 - (c9*t30 + s9*t39)*t41;
    out[10] = (c9*t42 - s9*t34)*t40 + t35 - (c9*t34 + s9*t42)*t41;
    out[11] = (c9*t43 - s9*t37)*t40 + t38 - (c9*t37 + s9*t43)*t41;
    (void)q;
    (void)p;
    (void)out;
}

/* 680 operations */
static void k_markers_jacobian_0(const double *restrict q, const double *restrict p, double *restrict out)
{
    const double c3 = cos(q[3]);
    const double s3 = sin(q[3]);
    const double c4 = cos(q[4]);
    const double s4 = sin(q[4]);
    const double c5 = cos(q[5]);
    const double s5 = sin(q[5]);
    const double c6 = cos(q[6]);
    const double s6 = sin(q[6]);
    const double c7 = cos(q[7]);
    const double s7 = sin(q[7]);
    const double c8 = cos(q[8]);
    const double s8 = sin(q[8]);
    const double c9 = cos(q[9]);
    const double s9 = sin(q[9]);
    const double t0 = q[0] - p[0]*s4;
    const double t1 = s3*s3;
    const double t2 = c4*c4;
    const double t3 = t1*t2;
    const double t4 = -t3;
    const double t5 = s4*s4;
    const double t6 = c3*c4;
    const double t7 = 1.0 + t6;
    const double t8 = t7*t7;
    const double t9 = t8 - t5;
    const double t10 = t4 + t9;
    const double t11 = 1.0/t7;
    const double t12 = 0.5*t11;
    const double t13 = t10*t12;
    const double t14 = p[0]*t13 + q[1];
    const double t15 = c4*s3;
    const double t16 = p[0]*t15 + q[2];
    const double t17 = c6*s4;
    const double t18 = c5*t17;
    const double t19 = t11*t15;
    const double t20 = t18*t19;
    const double t21 = s4*s6;
    const double t22 = c6*s5;
    const double t23 = t3 + t9;
    const double t24 = t12*t23;
    const double t25 = t20 + t21 + t22*t24;
    const double t26 = t0 - p[1]*t25;
    const double t27 = c5*c6;
    const double t28 = s6*t13;
    const double t29 = s5*t17;
    const double t30 = t29 - t15*t27 - t28;
    const double t31 = t14 - p[1]*t30;
    const double t32 = s6*t15;
    const double t33 = t4 + t5 + t8;
    const double t34 = t12*t33;
    const double t35 = t19*t29;
    const double t36 = t27*t34 + t35 - t32;
    const double t37 = t16 - p[1]*t36;
    const double t38 = c8*t25;
    const double t39 = c5*s7;
    const double t40 = c7*s5;
    const double t41 = s6*t39 - t40;
    const double t42 = s4*t41;
    const double t43 = t19*t42;
    const double t44 = s5*s7;
    const double t45 = s6*t44;
    const double t46 = c5*c7;
    const double t47 = t45 + t46;
    const double t48 = t24*t47 + t43 - s7*t17;
    const double t49 = s8*t48;
    const double t50 = t38 + t49;
    const double t51 = t26 - p[2]*t50;
    const double t52 = c8*t30;
    const double t53 = c6*s7;
    const double t54 = s4*t47;
    const double t55 = t13*t53 + t54 - t15*t41;
    const double t56 = s8*t55;
    const double t57 = t52 + t56;
    const double t58 = t31 - p[2]*t57;
    const double t59 = c8*t36;
    const double t60 = t15*t53 + t19*t54 + t34*t41;
    const double t61 = s8*t60;
    const double t62 = t59 + t61;
    const double t63 = t37 - p[2]*t62;
    const double t64 = c8*t48 - s8*t25;
    const double t65 = c9*t64;
    const double t66 = t65 - s9*t50;
    const double t67 = 0.8799890002062457*p[3];
    const double t68 = c9*t50;
    const double t69 = s9*t64;
    const double t70 = 0.47499406261132576*p[3];
    const double t71 = c9*t57;
    const double t72 = c8*t55 - s8*t30;
    const double t73 = s9*t72;
    const double t74 = c9*t72;
    const double t75 = t74 - s9*t57;
    const double t76 = c8*t60 - s8*t36;
    const double t77 = c9*t76;
    const double t78 = t77 - s9*t62;
    const double t79 = c9*t62;
    const double t80 = s9*t76;
    const double t81 = c3*t5;
    const double t82 = t11*t81;
    const double t83 = c4*t7;
    const double t84 = (t81 - t83)*t11;
    const double t85 = t84 - t82;
    const double t86 = p[0]*t85;
    const double t87 = 1.0/t8;
    const double t88 = t15*t87;
    const double t89 = 0.5*t88;
    const double t90 = s3*t2;
    const double t91 = 2.0*c3*t90;
    const double t92 = -2.0*s3*t83;
    const double t93 = (t92 - t91)*t12;
    const double t94 = t10*t89 + t93;
    const double t95 = p[0]*t94;
    const double t96 = s4*t87;
    const double t97 = c3*t96;
    const double t98 = 0.5*t97;
    const double t99 = 2.0*s4;
    const double t100 = c4*t99;
    const double t101 = t1*t100;
    const double t102 = -c3*t7*t99;
    const double t103 = t102 - t100;
    const double t104 = (t101 + t103)*t12 + t10*t98;
    const double t105 = p[0]*t104;
    const double t106 = t11*t3;
    const double t107 = (t3 - c3*t83)*t11;
    const double t108 = t106 - t107;
    const double t109 = p[0]*t108;
    const double t110 = s3*s4;
    const double t111 = t110*t6;
    const double t112 = t11*t111;
    const double t113 = (t110*t7 + t111)*t11;
    const double t114 = t112 - t113;
    const double t115 = p[0]*t114;
    const double t116 = s4*t11;
    const double t117 = t116*t6 + t3*t96;
    const double t118 = (t91 + t92)*t12 + t23*t89;
    const double t119 = t117*t27 + t118*t22;
    const double t120 = -p[1]*t119;
    const double t121 = s3*t5;
    const double t122 = (t90 - t121)*t11 + t121*t6*t87;
    const double t123 = (t103 - t101)*t12 + t23*t98;
    const double t124 = t122*t27 + t123*t22 - s6*t85;
    const double t125 = t86 - p[1]*t124;
    const double t126 = t24*t27 - t35;
    const double t127 = -p[1]*t126;
    const double t128 = t17 - c5*t19*t21 - s5*s6*t24;
    const double t129 = -p[1]*t128;
    const double t130 = t107 - t106;
    const double t131 = t130*t27 - s6*t94;
    const double t132 = t95 - p[1]*t131;
    const double t133 = t113 - t112;
    const double t134 = t82 - t84;
    const double t135 = t133*t27 + t134*t22 - s6*t104;
    const double t136 = t105 - p[1]*t135;
    const double t137 = c6*t15;
    const double t138 = s5*t137 + t18;
    const double t139 = -p[1]*t138;
    const double t140 = c6*t13;
    const double t141 = s5*t21;
    const double t142 = c5*t32 - t140 - t141;
    const double t143 = -p[1]*t142;
    const double t144 = 0.5*t33;
    const double t145 = t144*t88 + t93;
    const double t146 = t117*t22 + t145*t27 - s6*t108;
    const double t147 = t109 - p[1]*t146;
    const double t148 = (t100 + t101 + t102)*t12 + t144*t97;
    const double t149 = t122*t22 + t148*t27 - s6*t114;
    const double t150 = t115 - p[1]*t149;
    const double t151 = t20 - t22*t34;
    const double t152 = -p[1]*t151;
    const double t153 = -c5*s6*t34 - t137 - t141*t19;
    const double t154 = -p[1]*t153;
    const double t155 = t117*t41 + t118*t47;
    const double t156 = c8*t119 + s8*t155;
    const double t157 = t120 - p[2]*t156;
    const double t158 = t122*t41 + t123*t47 + t53*t85;
    const double t159 = c8*t124 + s8*t158;
    const double t160 = t125 - p[2]*t159;
    const double t161 = -t45 - t46;
    const double t162 = t15*t161;
    const double t163 = t116*t162 + t24*t41;
    const double t164 = c8*t126 + s8*t163;
    const double t165 = t127 - p[2]*t164;
    const double t166 = c6*t24*t44 + s7*t21 + t17*t19*t39;
    const double t167 = c8*t128 + s8*t166;
    const double t168 = t129 - p[2]*t167;
    const double t169 = s6*t46 + t44;
    const double t170 = t15*t169;
    const double t171 = s6*t40 - t39;
    const double t172 = t116*t170 + t171*t24 - c7*t17;
    const double t173 = s8*t172;
    const double t174 = -p[2]*t173;
    const double t175 = -p[2]*t64;
    const double t176 = t130*t41 + t53*t94;
    const double t177 = c8*t131 + s8*t176;
    const double t178 = t132 - p[2]*t177;
    const double t179 = t104*t53 + t133*t41 + t134*t47;
    const double t180 = c8*t135 + s8*t179;
    const double t181 = t136 - p[2]*t180;
    const double t182 = t42 - t162;
    const double t183 = c8*t138 + s8*t182;
    const double t184 = t139 - p[2]*t183;
    const double t185 = t17*t44;
    const double t186 = t185 - s7*t28 - t137*t39;
    const double t187 = c8*t142 + s8*t186;
    const double t188 = t143 - p[2]*t187;
    const double t189 = s4*t171;
    const double t190 = c7*t140 + t189 - t170;
    const double t191 = s8*t190;
    const double t192 = -p[2]*t191;
    const double t193 = -p[2]*t72;
    const double t194 = t108*t53 + t117*t47 + t145*t41;
    const double t195 = c8*t146 + s8*t194;
    const double t196 = t147 - p[2]*t195;
    const double t197 = t114*t53 + t122*t47 + t148*t41;
    const double t198 = c8*t149 + s8*t197;
    const double t199 = t150 - p[2]*t198;
    const double t200 = t161*t34 + t43;
    const double t201 = c8*t151 + s8*t200;
    const double t202 = t152 - p[2]*t201;
    const double t203 = c6*t34*t39 + t185*t19 - s7*t32;
    const double t204 = c8*t153 + s8*t203;
    const double t205 = t154 - p[2]*t204;
    const double t206 = c7*t137 + t169*t34 + t189*t19;
    const double t207 = s8*t206;
    const double t208 = -p[2]*t207;
    const double t209 = -p[2]*t76;
    const double t210 = c8*t155 - s8*t119;
    const double t211 = c8*t158 - s8*t124;
    const double t212 = c8*t163 - s8*t126;
    const double t213 = c8*t166 - s8*t128;
    const double t214 = c8*t172;
    const double t215 = -t38 - t49;
    const double t216 = -t69;
    const double t217 = c8*t176 - s8*t131;
    const double t218 = c8*t179 - s8*t135;
    const double t219 = c8*t182 - s8*t138;
    const double t220 = c8*t186 - s8*t142;
    const double t221 = c8*t190;
    const double t222 = -t52 - t56;
    const double t223 = -t73;
    const double t224 = c8*t194 - s8*t146;
    const double t225 = c8*t197 - s8*t149;
    const double t226 = c8*t200 - s8*t151;
    const double t227 = c8*t203 - s8*t153;
    const double t228 = c8*t206;
    const double t229 = -t59 - t61;
    const double t230 = -t80;
    out[0] = t0;
    out[1] = t14;
    out[2] = t16;
    out[3] = t26;
    out[4] = t31;
    out[5] = t37;
    out[6] = t51;
    out[7] = t58;
    out[8] = t63;
    out[9] = t51 + t66*t67 - (t68 + t69)*t70;
    out[10] = t58 + t67*t75 - (t71 + t73)*t70;
    out[11] = t63 + t67*t78 - (t79 + t80)*t70;
    out[12] = 1.0;
    out[16] = t86;
    out[23] = 1.0;
    out[25] = t95;
    out[26] = t105;
    out[34] = 1.0;
    out[35] = t109;
    out[36] = t115;
    out[42] = 1.0;
    out[45] = t120;
    out[46] = t125;
    out[47] = t127;
    out[48] = t129;
    out[53] = 1.0;
    out[55] = t132;
    out[56] = t136;
    out[57] = t139;
    out[58] = t143;
    out[64] = 1.0;
    out[65] = t147;
    out[66] = t150;
    out[67] = t152;
    out[68] = t154;
    out[72] = 1.0;
    out[75] = t157;
    out[76] = t160;
    out[77] = t165;
    out[78] = t168;
    out[79] = t174;
    out[80] = t175;
    out[83] = 1.0;
    out[85] = t178;
    out[86] = t181;
    out[87] = t184;
    out[88] = t188;
    out[89] = t192;
    out[90] = t193;
    out[94] = 1.0;
    out[95] = t196;
    out[96] = t199;
    out[97] = t202;
    out[98] = t205;
    out[99] = t208;
    out[100] = t209;
    out[102] = 1.0;
    out[105] = (c9*t210 - s9*t156)*t67 + t157 - (c9*t156 + s9*t210)*t70;
    out[106] = (c9*t211 - s9*t159)*t67 + t160 - (c9*t159 + s9*t211)*t70;
    out[107] = (c9*t212 - s9*t164)*t67 + t165 - (c9*t164 + s9*t212)*t70;
    out[108] = (c9*t213 - s9*t167)*t67 + t168 - (c9*t167 + s9*t213)*t70;
    out[109] = (c9*t214 - s9*t173)*t67 + t174 - (c9*t173 + s9*t214)*t70;
    out[110] = (c9*t215 + t216)*t67 + t175 - (s9*t215 + t65)*t70;
    out[111] = (t216 - t68)*t67 - t66*t70;
    out[113] = 1.0;
    out[115] = (c9*t217 - s9*t177)*t67 + t178 - (c9*t177 + s9*t217)*t70;
    out[116] = (c9*t218 - s9*t180)*t67 + t181 - (c9*t180 + s9*t218)*t70;
    out[117] = (c9*t219 - s9*t183)*t67 + t184 - (c9*t183 + s9*t219)*t70;
    out[118] = (c9*t220 - s9*t187)*t67 + t188 - (c9*t187 + s9*t220)*t70;
    out[119] = (c9*t221 - s9*t191)*t67 + t192 - (c9*t191 + s9*t221)*t70;
    out[120] = (c9*t222 + t223)*t67 + t193 - (s9*t222 + t74)*t70;
    out[121] = (t223 - t71)*t67 - t70*t75;
    out[124] = 1.0;
    out[125] = (c9*t224 - s9*t195)*t67 + t196 - (c9*t195 + s9*t224)*t70;
    out[126] = (c9*t225 - s9*t198)*t67 + t199 - (c9*t198 + s9*t225)*t70;
    out[127] = (c9*t226 - s9*t201)*t67 + t202 - (c9*t201 + s9*t226)*t70;
    out[128] = (c9*t227 - s9*t204)*t67 + t205 - (c9*t204 + s9*t227)*t70;
    out[129] = (c9*t228 - s9*t207)*t67 + t208 - (c9*t207 + s9*t228)*t70;
    out[130] = (c9*t229 + t230)*t67 + t209 - (s9*t229 + t77)*t70;
    out[131] = (t230 - t79)*t67 - t70*t78;
    (void)q;
    (void)p;
    (void)out;
}

/* 130 operations */
static void k_params_jacobian_0(const double *restrict q, const double *restrict p, double *restrict out)
{
    const double c3 = cos(q[3]);
    const double s3 = sin(q[3]);
    const double c4 = cos(q[4]);
    const double s4 = sin(q[4]);
    const double c5 = cos(q[5]);
    const double s5 = sin(q[5]);
    const double c6 = cos(q[6]);
    const double s6 = sin(q[6]);
    const double c7 = cos(q[7]);
    const double s7 = sin(q[7]);
    const double c8 = cos(q[8]);
    const double s8 = sin(q[8]);
    const double c9 = cos(q[9]);
    const double s9 = sin(q[9]);
    const double t0 = -s4;
    const double t1 = c4*c4*s3*s3;
    const double t2 = -t1;
    const double t3 = s4*s4;
    const double t4 = 1.0 + c3*c4;
    const double t5 = t4*t4;
    const double t6 = t5 - t3;
    const double t7 = 1.0/t4;
    const double t8 = 0.5*t7;
    const double t9 = (t2 + t6)*t8;
    const double t10 = c4*s3;
    const double t11 = c6*s4;
    const double t12 = t10*t7;
    const double t13 = (t1 + t6)*t8;
    const double t14 = c5*t11*t12 + c6*s5*t13 + s4*s6;
    const double t15 = -t14;
    const double t16 = c6*t10;
    const double t17 = s5*t11;
    const double t18 = t17 - c5*t16 - s6*t9;
    const double t19 = -t18;
    const double t20 = (t2 + t3 + t5)*t8;
    const double t21 = c5*c6*t20 + t12*t17 - s6*t10;
    const double t22 = -t21;
    const double t23 = s6*s7;
    const double t24 = c5*t23 - c7*s5;
    const double t25 = t10*t24;
    const double t26 = c5*c7 + s5*t23;
    const double t27 = s4*t25*t7 + t13*t26 - s7*t11;
    const double t28 = c8*t14 + s8*t27;
    const double t29 = -t28;
    const double t30 = s4*t26;
    const double t31 = c6*s7*t9 + t30 - t25;
    const double t32 = c8*t18 + s8*t31;
    const double t33 = -t32;
    const double t34 = s7*t16 + t12*t30 + t20*t24;
    const double t35 = c8*t21 + s8*t34;
    const double t36 = -t35;
    const double t37 = c8*t27 - s8*t14;
    const double t38 = c8*t31 - s8*t18;
    const double t39 = c8*t34 - s8*t21;
    out[0] = t0;
    out[4] = t9;
    out[8] = t10;
    out[12] = t0;
    out[13] = t15;
    out[16] = t9;
    out[17] = t19;
    out[20] = t10;
    out[21] = t22;
    out[24] = t0;
    out[25] = t15;
    out[26] = t29;
    out[28] = t9;
    out[29] = t19;
    out[30] = t33;
    out[32] = t10;
    out[33] = t22;
    out[34] = t36;
    out[36] = t0;
    out[37] = t15;
    out[38] = t29;
    out[39] = 0.8799890002062457*(c9*t37 - s9*t28) - 0.47499406261132576*(c9*t28 + s9*t37);
    out[40] = t9;
    out[41] = t19;
    out[42] = t33;
    out[43] = 0.8799890002062457*(c9*t38 - s9*t32) - 0.47499406261132576*(c9*t32 + s9*t38);
    out[44] = t10;
    out[45] = t22;
    out[46] = t36;
    out[47] = 0.8799890002062457*(c9*t39 - s9*t35) - 0.47499406261132576*(c9*t35 + s9*t39);
    (void)q;
    (void)p;
    (void)out;
}

/* 146 operations */
static void k_joints_0(const double *restrict q, const double *restrict p, double *restrict out)
{
    const double c3 = cos(q[3]);
    const double s3 = sin(q[3]);
    const double c4 = cos(q[4]);
    const double s4 = sin(q[4]);
    const double c5 = cos(q[5]);
    const double s5 = sin(q[5]);
    const double c6 = cos(q[6]);
    const double s6 = sin(q[6]);
    const double c7 = cos(q[7]);
    const double s7 = sin(q[7]);
    const double c8 = cos(q[8]);
    const double s8 = sin(q[8]);
    const double c9 = cos(q[9]);
    const double s9 = sin(q[9]);
    const double t0 = q[0] - p[0]*s4;
    const double t1 = s4*s4;
    const double t2 = -t1;
    const double t3 = c4*c4*s3*s3;
    const double t4 = 1.0 + c3*c4;
    const double t5 = t4*t4;
    const double t6 = t5 - t3;
    const double t7 = 1.0/t4;
    const double t8 = 0.5*t7;
    const double t9 = (t2 + t6)*t8;
    const double t10 = p[0]*t9 + q[1];
    const double t11 = c4*s3;
    const double t12 = p[0]*t11 + q[2];
    const double t13 = c6*s4;
    const double t14 = t11*t7;
    const double t15 = (t2 + t3 + t5)*t8;
    const double t16 = c5*t13*t14 + c6*s5*t15 + s4*s6;
    const double t17 = t0 - p[1]*t16;
    const double t18 = c6*t11;
    const double t19 = s5*t13;
    const double t20 = t19 - c5*t18 - s6*t9;
    const double t21 = t10 - p[1]*t20;
    const double t22 = (t1 + t6)*t8;
    const double t23 = c5*c6*t22 + t14*t19 - s6*t11;
    const double t24 = t12 - p[1]*t23;
    const double t25 = s6*s7;
    const double t26 = c5*t25 - c7*s5;
    const double t27 = t11*t26;
    const double t28 = c5*c7 + s5*t25;
    const double t29 = s4*t27*t7 + t15*t28 - s7*t13;
    const double t30 = c8*t16 + s8*t29;
    const double t31 = t17 - p[2]*t30;
    const double t32 = s4*t28;
    const double t33 = c6*s7*t9 + t32 - t27;
    const double t34 = c8*t20 + s8*t33;
    const double t35 = t21 - p[2]*t34;
    const double t36 = s7*t18 + t14*t32 + t22*t26;
    const double t37 = c8*t23 + s8*t36;
    const double t38 = t24 - p[2]*t37;
    const double t39 = c8*t29 - s8*t16;
    const double t40 = 0.8799890002062457*p[3];
    const double t41 = 0.47499406261132576*p[3];
    const double t42 = c8*t33 - s8*t20;
    const double t43 = c8*t36 - s8*t23;
    out[0] = q[0];
    out[1] = q[1];
    out[2] = q[2];
    out[3] = t0;
    out[4] = t10;
    out[5] = t12;
    out[6] = t17;
    out[7] = t21;
    out[8] = t24;
    out[9] = t31;
    out[10] = t35;
    out[11] = t38;
    out[12] = (c9*t39 - s9*t30)*t40 + t31 - (c9*t30 + s9*t39)*t41;
    out[13] = (c9*t42 - s9*t34)*t40 + t35 - (c9*t34 + s9*t42)*t41;
    out[14] = (c9*t43 - s9*t37)*t40 + t38 - (c9*t37 + s9*t43)*t41;
    (void)q;
    (void)p;
    (void)out;
}

static void one_markers(const double *q, const double *p, double *out)
{
    memset(out, 0, (3 * NM) * sizeof(double)); /* structural zeros; kernels write the rest */
    k_markers_0(q, p, out);
}

void gam_markers(const double *q, const double *p, double *out, int n)
{
    for (int i = 0; i < n; ++i)
        one_markers(q + (long)i * NS, p, out + (long)i * (3 * NM));
}

static void one_markers_jacobian(const double *q, const double *p, double *out)
{
    memset(out, 0, (N_MJ) * sizeof(double)); /* structural zeros; kernels write the rest */
    k_markers_jacobian_0(q, p, out);
}

void gam_markers_jacobian(const double *q, const double *p, double *out, int n)
{
    for (int i = 0; i < n; ++i)
        one_markers_jacobian(q + (long)i * NS, p, out + (long)i * (N_MJ));
}

static void one_params_jacobian(const double *q, const double *p, double *out)
{
    memset(out, 0, (N_PJ) * sizeof(double)); /* structural zeros; kernels write the rest */
    k_params_jacobian_0(q, p, out);
}

void gam_params_jacobian(const double *q, const double *p, double *out, int n)
{
    for (int i = 0; i < n; ++i)
        one_params_jacobian(q + (long)i * NS, p, out + (long)i * (N_PJ));
}

static void one_joints(const double *q, const double *p, double *out)
{
    memset(out, 0, (NJ) * sizeof(double)); /* structural zeros; kernels write the rest */
    k_joints_0(q, p, out);
}

void gam_joints(const double *q, const double *p, double *out, int n)
{
    for (int i = 0; i < n; ++i)
        one_joints(q + (long)i * NS, p, out + (long)i * (NJ));
}

const char *gam_model_name(void) { return model_name; }

void gam_sizes(int *out)
{
    out[0] = NS;
    out[1] = NP;
    out[2] = NM;
    out[3] = NJ / 3 - 1;
}

/* OpenCV pinhole + radial-tangential distortion (as cv2.projectPoints, skew ignored), printed
 * from codegen.projection. cam: packed row (21,); X (3,) world metres; out: u, v pixels, then for
 * project_jacobian d(u, v)/dX (2, 3) row-major. */
/* 53 operations */
static void project(const double *restrict cam, const double *restrict X, double *restrict out)
{
    const double t0 = X[0]*cam[15] + X[1]*cam[16] + X[2]*cam[17] + cam[20];
    const double t1 = 1.0/(t0*t0);
    const double t2 = X[0]*cam[12] + X[1]*cam[13] + X[2]*cam[14] + cam[19];
    const double t3 = t1*t2*t2;
    const double t4 = X[0]*cam[9] + X[1]*cam[10] + X[2]*cam[11] + cam[18];
    const double t5 = t1*t4*t4;
    const double t6 = 2.0*t1*t2*t4;
    const double t7 = t3 + t5;
    const double t8 = (((cam[5] + cam[8]*t7)*t7 + cam[4])*t7 + 1.0)/t0;
    out[0] = ((3.0*t5 + t3)*cam[7] + cam[6]*t6 + t4*t8)*cam[0] + cam[2];
    out[1] = ((3.0*t3 + t5)*cam[6] + cam[7]*t6 + t2*t8)*cam[1] + cam[3];
}

/* 134 operations */
static void project_jacobian(const double *restrict cam, const double *restrict X, double *restrict out)
{
    const double t0 = X[0]*cam[15] + X[1]*cam[16] + X[2]*cam[17] + cam[20];
    const double t1 = 1.0/(t0*t0);
    const double t2 = X[0]*cam[12] + X[1]*cam[13] + X[2]*cam[14] + cam[19];
    const double t3 = t1*t2*t2;
    const double t4 = X[0]*cam[9] + X[1]*cam[10] + X[2]*cam[11] + cam[18];
    const double t5 = t1*t4*t4;
    const double t6 = cam[6]*t2;
    const double t7 = t1*t4;
    const double t8 = 2.0*t7;
    const double t9 = 1.0/t0;
    const double t10 = t3 + t5;
    const double t11 = cam[8]*t10;
    const double t12 = cam[5] + t11;
    const double t13 = cam[4] + t10*t12;
    const double t14 = 1.0 + t10*t13;
    const double t15 = t14*t9;
    const double t16 = t1*t2;
    const double t17 = cam[12]*t9 - cam[15]*t16;
    const double t18 = 2.0*t9;
    const double t19 = t18*t2;
    const double t20 = ((t11*t19 + t12*t19)*t10 + t13*t19)*t9;
    const double t21 = t18*t4;
    const double t22 = cam[6]*t21 + cam[7]*t19;
    const double t23 = (t20*t4 + t22)*cam[0];
    const double t24 = cam[9]*t9 - cam[15]*t7;
    const double t25 = 6.0*t9;
    const double t26 = ((t11*t21 + t12*t21)*t10 + t13*t21)*t9;
    const double t27 = (cam[6]*t19 + cam[7]*t25*t4 + t14 + t26*t4)*cam[0];
    const double t28 = cam[13]*t9 - cam[16]*t16;
    const double t29 = cam[10]*t9 - cam[16]*t7;
    const double t30 = cam[14]*t9 - cam[17]*t16;
    const double t31 = cam[11]*t9 - cam[17]*t7;
    const double t32 = (cam[7]*t21 + t14 + t2*t20 + t25*t6)*cam[1];
    const double t33 = (t2*t26 + t22)*cam[1];
    out[0] = ((3.0*t5 + t3)*cam[7] + t15*t4 + t6*t8)*cam[0] + cam[2];
    out[1] = ((3.0*t3 + t5)*cam[6] + cam[7]*t2*t8 + t15*t2)*cam[1] + cam[3];
    out[2] = t17*t23 + t24*t27;
    out[3] = t23*t28 + t27*t29;
    out[4] = t23*t30 + t27*t31;
    out[5] = t17*t32 + t24*t33;
    out[6] = t28*t32 + t29*t33;
    out[7] = t30*t32 + t31*t33;
}

/* Rows 2k, 2k + 1 of H for one marker: D (2, 3) times the marker's Jacobian J (3, NS), printed
 * with the structural zeros and ones of J resolved at generation time. */
/* 16 operations */
static void chain_m0(const double *restrict D, const double *restrict J, double *restrict H)
{
    memset(H, 0, 2 * NS * sizeof(double));
    H[0] = D[0];
    H[1] = D[1];
    H[2] = D[2];
    H[3] = D[1]*J[13] + D[2]*J[23];
    H[4] = D[0]*J[4] + D[1]*J[14] + D[2]*J[24];
    H[10] = D[3];
    H[11] = D[4];
    H[12] = D[5];
    H[13] = D[4]*J[13] + D[5]*J[23];
    H[14] = D[3]*J[4] + D[4]*J[14] + D[5]*J[24];
    (void)D;
    (void)J;
}

/* 40 operations */
static void chain_m1(const double *restrict D, const double *restrict J, double *restrict H)
{
    memset(H, 0, 2 * NS * sizeof(double));
    H[0] = D[0];
    H[1] = D[1];
    H[2] = D[2];
    H[3] = D[0]*J[3] + D[1]*J[13] + D[2]*J[23];
    H[4] = D[0]*J[4] + D[1]*J[14] + D[2]*J[24];
    H[5] = D[0]*J[5] + D[1]*J[15] + D[2]*J[25];
    H[6] = D[0]*J[6] + D[1]*J[16] + D[2]*J[26];
    H[10] = D[3];
    H[11] = D[4];
    H[12] = D[5];
    H[13] = D[3]*J[3] + D[4]*J[13] + D[5]*J[23];
    H[14] = D[3]*J[4] + D[4]*J[14] + D[5]*J[24];
    H[15] = D[3]*J[5] + D[4]*J[15] + D[5]*J[25];
    H[16] = D[3]*J[6] + D[4]*J[16] + D[5]*J[26];
    (void)D;
    (void)J;
}

/* 60 operations */
static void chain_m2(const double *restrict D, const double *restrict J, double *restrict H)
{
    memset(H, 0, 2 * NS * sizeof(double));
    H[0] = D[0];
    H[1] = D[1];
    H[2] = D[2];
    H[3] = D[0]*J[3] + D[1]*J[13] + D[2]*J[23];
    H[4] = D[0]*J[4] + D[1]*J[14] + D[2]*J[24];
    H[5] = D[0]*J[5] + D[1]*J[15] + D[2]*J[25];
    H[6] = D[0]*J[6] + D[1]*J[16] + D[2]*J[26];
    H[7] = D[0]*J[7] + D[1]*J[17] + D[2]*J[27];
    H[8] = D[0]*J[8] + D[1]*J[18] + D[2]*J[28];
    H[10] = D[3];
    H[11] = D[4];
    H[12] = D[5];
    H[13] = D[3]*J[3] + D[4]*J[13] + D[5]*J[23];
    H[14] = D[3]*J[4] + D[4]*J[14] + D[5]*J[24];
    H[15] = D[3]*J[5] + D[4]*J[15] + D[5]*J[25];
    H[16] = D[3]*J[6] + D[4]*J[16] + D[5]*J[26];
    H[17] = D[3]*J[7] + D[4]*J[17] + D[5]*J[27];
    H[18] = D[3]*J[8] + D[4]*J[18] + D[5]*J[28];
    (void)D;
    (void)J;
}

/* 70 operations */
static void chain_m3(const double *restrict D, const double *restrict J, double *restrict H)
{
    memset(H, 0, 2 * NS * sizeof(double));
    H[0] = D[0];
    H[1] = D[1];
    H[2] = D[2];
    H[3] = D[0]*J[3] + D[1]*J[13] + D[2]*J[23];
    H[4] = D[0]*J[4] + D[1]*J[14] + D[2]*J[24];
    H[5] = D[0]*J[5] + D[1]*J[15] + D[2]*J[25];
    H[6] = D[0]*J[6] + D[1]*J[16] + D[2]*J[26];
    H[7] = D[0]*J[7] + D[1]*J[17] + D[2]*J[27];
    H[8] = D[0]*J[8] + D[1]*J[18] + D[2]*J[28];
    H[9] = D[0]*J[9] + D[1]*J[19] + D[2]*J[29];
    H[10] = D[3];
    H[11] = D[4];
    H[12] = D[5];
    H[13] = D[3]*J[3] + D[4]*J[13] + D[5]*J[23];
    H[14] = D[3]*J[4] + D[4]*J[14] + D[5]*J[24];
    H[15] = D[3]*J[5] + D[4]*J[15] + D[5]*J[25];
    H[16] = D[3]*J[6] + D[4]*J[16] + D[5]*J[26];
    H[17] = D[3]*J[7] + D[4]*J[17] + D[5]*J[27];
    H[18] = D[3]*J[8] + D[4]*J[18] + D[5]*J[28];
    H[19] = D[3]*J[9] + D[4]*J[19] + D[5]*J[29];
    (void)D;
    (void)J;
}

typedef void (*chain_fn)(const double *, const double *, double *);
static const chain_fn chains[4] = { chain_m0, chain_m1, chain_m2, chain_m3,  };

static void measure_pair(const double *mj, const double *cam, int m, double *y, double *H)
{
    double uvD[8]; /* u, v, then d(u, v)/dX (2, 3) */
    project_jacobian(cam, mj + 3 * m, uvD);
    y[0] = uvD[0];
    y[1] = uvD[1];
    chains[m](uvD + 2, mj + 3 * NM + 3 * m * NS, H);
}

/* y (2 npairs,), H (2 npairs, NS) for one state; pairs (npairs, 2) = (camera, marker). */
void gam_measure(const double *q, const double *p, const double *cams, const int *pairs, int npairs,
                 double *y, double *H)
{
    double mj[N_MJ];
    one_markers_jacobian(q, p, mj);
    for (int k = 0; k < npairs; ++k)
        measure_pair(mj, cams + 21 * pairs[2 * k], pairs[2 * k + 1], y + 2 * k, H + 2L * k * NS);
}

/* Every camera x every marker, camera-major. */
void gam_measure_all(const double *q, const double *p, const double *cams, int ncam, double *y, double *H)
{
    double mj[N_MJ];
    one_markers_jacobian(q, p, mj);
    for (int c = 0; c < ncam; ++c)
        for (int m = 0; m < NM; ++m) {
            const long k = (long)c * NM + m;
            measure_pair(mj, cams + 21 * c, m, y + 2 * k, H + 2 * k * NS);
        }
}

/* Y (n, 2 npairs) pixels for n states Q (n, NS); no Jacobian. */
void gam_measure_batch(const double *Q, const double *p, const double *cams, const int *pairs,
                       int npairs, double *Y, int n)
{
    double x[3 * NM];
    for (int i = 0; i < n; ++i) {
        one_markers(Q + (long)i * NS, p, x);
        double *y = Y + 2L * i * npairs;
        for (int k = 0; k < npairs; ++k)
            project(cams + 21 * pairs[2 * k], x + 3 * pairs[2 * k + 1], y + 2 * k);
    }
}

/* Y (n, 2 npairs) and H (n, 2 npairs, NS) for n states Q (n, NS). */
void gam_measure_jacobian_batch(const double *Q, const double *p, const double *cams, const int *pairs,
                                int npairs, double *Y, double *H, int n)
{
    for (int i = 0; i < n; ++i)
        gam_measure(Q + (long)i * NS, p, cams, pairs, npairs, Y + 2L * i * npairs, H + 2L * i * npairs * NS);
}

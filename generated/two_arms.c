/* Generated measurement model two_arms -- generated, do not edit.
 * Source: two_arms (sha256 718dba2014ebdfd53bf4791c5210f3e44bb991f3fd96f20b2dd815e495c043b4)
 * Generator: gamodel codegen 0.2.0
 * Regenerate with: gamodel generate two_arms
 * Operation counts (C kernels, after cse): markers 402, markers_jacobian 1803, params_jacobian 371, joints 369
 * Measurement (gam_measure_all, 1 / 2 / 3 cameras): 3343 / 4883 / 6423 operations
 * (markers_jacobian + 134 per projection with its Jacobian + the chain rule per marker).
 *
 * Layouts (row-major, per state): markers (N_MARKER, 3); markers_jacobian: positions (N_MARKER, 3)
 * then d/dq (N_MARKER, 3, N_STATE); params_jacobian (N_MARKER, 3, N_PARAM); joints (N_SEGMENT + 1, 3).
 * Cameras: packed rows fx, fy, cx, cy, k1, k2, p1, p2, k3, R (9, row-major), t (3).
 */
#include <math.h>
#include <string.h>

#define NS 22
#define NP 8
#define NM 8
#define NJ 27
#define N_MJ 552
#define N_PJ 192

static const char model_name[] = "two_arms";

/* 216 operations */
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
    const double c10 = cos(q[10]);
    const double s10 = sin(q[10]);
    const double c11 = cos(q[11]);
    const double s11 = sin(q[11]);
    const double c12 = cos(q[12]);
    const double s12 = sin(q[12]);
    const double c13 = cos(q[13]);
    const double s13 = sin(q[13]);
    const double c14 = cos(q[14]);
    const double s14 = sin(q[14]);
    const double t0 = s5*s5;
    const double t1 = -t0;
    const double t2 = c5*c5*s4*s4;
    const double t3 = 1.0 + c4*c5;
    const double t4 = t3*t3;
    const double t5 = t4 - t2;
    const double t6 = t1 + t5;
    const double t7 = 1.0/t3;
    const double t8 = 0.5*s3;
    const double t9 = t7*t8;
    const double t10 = c3*s5;
    const double t11 = -t10 - t6*t9;
    const double t12 = p[0]*t11 + q[0];
    const double t13 = 0.5*c3;
    const double t14 = t13*t7;
    const double t15 = s3*s5;
    const double t16 = -t15;
    const double t17 = t14*t6 + t16;
    const double t18 = p[0]*t17 + q[1];
    const double t19 = c5*s4;
    const double t20 = p[0]*t19 + q[2];
    const double t21 = t19*t7;
    const double t22 = s3*t19 + t10*t21;
    const double t23 = c6*c7;
    const double t24 = t1 + t2 + t4;
    const double t25 = t14*t24 + t16;
    const double t26 = c7*s6;
    const double t27 = t22*t23 + t25*t26 - s7*t11;
    const double t28 = t12 - p[1]*t27;
    const double t29 = t15*t21 - c3*t19;
    const double t30 = t10 + t24*t9;
    const double t31 = t23*t29 + t26*t30 - s7*t17;
    const double t32 = t18 - p[1]*t31;
    const double t33 = 0.5*(t0 + t5)*t7;
    const double t34 = s5*t21;
    const double t35 = t23*t33 + t26*t34 - s7*t19;
    const double t36 = t20 - p[1]*t35;
    const double t37 = c6*s8;
    const double t38 = c8*s6;
    const double t39 = s7*t37 - t38;
    const double t40 = c7*t11;
    const double t41 = s6*s8;
    const double t42 = c6*c8;
    const double t43 = s7*t41 + t42;
    const double t44 = s8*t40 + t22*t39 + t25*t43;
    const double t45 = c9*t27 - s9*t44;
    const double t46 = t28 - p[2]*t45;
    const double t47 = c7*t17;
    const double t48 = s8*t47 + t29*t39 + t30*t43;
    const double t49 = c9*t31 - s9*t48;
    const double t50 = t32 - p[2]*t49;
    const double t51 = c7*t19;
    const double t52 = s8*t51 + t33*t39 + t34*t43;
    const double t53 = c9*t35 - s9*t52;
    const double t54 = t36 - p[2]*t53;
    const double t55 = c11*c12;
    const double t56 = c12*s11;
    const double t57 = s10*t56 - c10*s12;
    const double t58 = s7*t42 + t41;
    const double t59 = s7*t38 - t37;
    const double t60 = c10*t56 + s10*s12;
    const double t61 = 1.0 + c13*c14;
    const double t62 = (t61*t61 - c14*c14*s13*s13 - s14*s14)/t61;
    out[0] = t12;
    out[1] = t18;
    out[2] = t20;
    out[3] = t28;
    out[4] = t32;
    out[5] = t36;
    out[6] = t46;
    out[7] = t50;
    out[8] = t54;
    out[9] = t46 - ((c8*t40 + t22*t58 + t25*t59)*t57 + (c9*t44 + s9*t27)*t60 + t45*t55)*p[3];
    out[10] = t50 - ((c8*t47 + t29*t58 + t30*t59)*t57 + (c9*t48 + s9*t31)*t60 + t49*t55)*p[3];
    out[11] = t54 - ((c8*t51 + t33*t58 + t34*t59)*t57 + (c9*t52 + s9*t35)*t60 + t53*t55)*p[3];
    out[12] = q[0] - (-c3*s14 - t62*t8)*p[4];
    out[13] = q[1] - (t13*t62 - s14*s3)*p[4];
    out[14] = q[2] - c14*p[4]*s13;
    (void)q;
    (void)p;
    (void)out;
}

/* 186 operations */
static void k_markers_1(const double *restrict q, const double *restrict p, double *restrict out)
{
    const double c3 = cos(q[3]);
    const double s3 = sin(q[3]);
    const double c13 = cos(q[13]);
    const double s13 = sin(q[13]);
    const double c14 = cos(q[14]);
    const double s14 = sin(q[14]);
    const double c15 = cos(q[15]);
    const double s15 = sin(q[15]);
    const double c16 = cos(q[16]);
    const double s16 = sin(q[16]);
    const double c17 = cos(q[17]);
    const double s17 = sin(q[17]);
    const double c18 = cos(q[18]);
    const double s18 = sin(q[18]);
    const double c19 = cos(q[19]);
    const double s19 = sin(q[19]);
    const double c20 = cos(q[20]);
    const double s20 = sin(q[20]);
    const double c21 = cos(q[21]);
    const double s21 = sin(q[21]);
    const double t0 = c14*s13;
    const double t1 = c3*s14;
    const double t2 = 1.0 + c13*c14;
    const double t3 = 1.0/t2;
    const double t4 = t0*t3;
    const double t5 = s3*t0 + t1*t4;
    const double t6 = c15*c16;
    const double t7 = s14*s14;
    const double t8 = -t7;
    const double t9 = c14*c14*s13*s13;
    const double t10 = t2*t2;
    const double t11 = t10 - t9;
    const double t12 = t11 + t8;
    const double t13 = 0.5*t3;
    const double t14 = s3*t13;
    const double t15 = -t1 - t12*t14;
    const double t16 = s14*s3;
    const double t17 = -t16;
    const double t18 = t10 + t8 + t9;
    const double t19 = c3*t13;
    const double t20 = t17 + t18*t19;
    const double t21 = c16*s15;
    const double t22 = t20*t21 + t5*t6 - s16*t15;
    const double t23 = q[0] - p[4]*t15 - p[5]*t22;
    const double t24 = t12*t19 + t17;
    const double t25 = t16*t4 - c3*t0;
    const double t26 = t1 + t14*t18;
    const double t27 = t21*t26 + t25*t6 - s16*t24;
    const double t28 = q[1] - p[4]*t24 - p[5]*t27;
    const double t29 = (t11 + t7)*t13;
    const double t30 = s14*t4;
    const double t31 = t21*t30 + t29*t6 - s16*t0;
    const double t32 = q[2] - p[4]*t0 - p[5]*t31;
    const double t33 = c15*s17;
    const double t34 = c17*s15;
    const double t35 = s16*t33 - t34;
    const double t36 = c16*t15;
    const double t37 = s15*s17;
    const double t38 = c15*c17;
    const double t39 = s16*t37 + t38;
    const double t40 = s17*t36 + t20*t39 + t35*t5;
    const double t41 = c18*t22 - s18*t40;
    const double t42 = t23 - p[6]*t41;
    const double t43 = c16*t24;
    const double t44 = s17*t43 + t25*t35 + t26*t39;
    const double t45 = c18*t27 - s18*t44;
    const double t46 = t28 - p[6]*t45;
    const double t47 = c16*t0;
    const double t48 = s17*t47 + t29*t35 + t30*t39;
    const double t49 = c18*t31 - s18*t48;
    const double t50 = t32 - p[6]*t49;
    const double t51 = c20*c21;
    const double t52 = c21*s20;
    const double t53 = s19*t52 - c19*s21;
    const double t54 = s16*t38 + t37;
    const double t55 = s16*t34 - t33;
    const double t56 = c19*t52 + s19*s21;
    out[15] = t23;
    out[16] = t28;
    out[17] = t32;
    out[18] = t42;
    out[19] = t46;
    out[20] = t50;
    out[21] = t42 - ((c17*t36 + t20*t55 + t5*t54)*t53 + (c18*t40 + s18*t22)*t56 + t41*t51)*p[7];
    out[22] = t46 - ((c17*t43 + t25*t54 + t26*t55)*t53 + (c18*t44 + s18*t27)*t56 + t45*t51)*p[7];
    out[23] = t50 - ((c17*t47 + t29*t54 + t30*t55)*t53 + (c18*t48 + s18*t31)*t56 + t49*t51)*p[7];
    (void)q;
    (void)p;
    (void)out;
}

/* 947 operations */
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
    const double c10 = cos(q[10]);
    const double s10 = sin(q[10]);
    const double c11 = cos(q[11]);
    const double s11 = sin(q[11]);
    const double c12 = cos(q[12]);
    const double s12 = sin(q[12]);
    const double c13 = cos(q[13]);
    const double s13 = sin(q[13]);
    const double c14 = cos(q[14]);
    const double s14 = sin(q[14]);
    const double t0 = s5*s5;
    const double t1 = -t0;
    const double t2 = s4*s4;
    const double t3 = c5*c5;
    const double t4 = t2*t3;
    const double t5 = c4*c5;
    const double t6 = 1.0 + t5;
    const double t7 = t6*t6;
    const double t8 = t7 - t4;
    const double t9 = t1 + t8;
    const double t10 = 1.0/t6;
    const double t11 = 0.5*t10;
    const double t12 = s3*t11;
    const double t13 = c3*s5;
    const double t14 = -t13;
    const double t15 = t14 - t12*t9;
    const double t16 = p[0]*t15;
    const double t17 = q[0] + t16;
    const double t18 = c3*t11;
    const double t19 = t18*t9;
    const double t20 = s3*s5;
    const double t21 = -t20;
    const double t22 = t19 + t21;
    const double t23 = p[0]*t22 + q[1];
    const double t24 = c5*s4;
    const double t25 = p[0]*t24 + q[2];
    const double t26 = t10*t24;
    const double t27 = s3*t24 + t13*t26;
    const double t28 = c6*c7;
    const double t29 = s7*t15;
    const double t30 = t1 + t4 + t7;
    const double t31 = t18*t30 + t21;
    const double t32 = c7*s6;
    const double t33 = t27*t28 + t31*t32 - t29;
    const double t34 = -p[1]*t33;
    const double t35 = t17 + t34;
    const double t36 = c3*t24;
    const double t37 = t20*t26;
    const double t38 = t37 - t36;
    const double t39 = s7*t22;
    const double t40 = t12*t30;
    const double t41 = t13 + t40;
    const double t42 = t28*t38 + t32*t41 - t39;
    const double t43 = t23 - p[1]*t42;
    const double t44 = s7*t24;
    const double t45 = t0 + t8;
    const double t46 = t11*t45;
    const double t47 = s5*t10;
    const double t48 = t24*t47;
    const double t49 = t28*t46 + t32*t48 - t44;
    const double t50 = t25 - p[1]*t49;
    const double t51 = c6*s8;
    const double t52 = s7*t51;
    const double t53 = c8*s6;
    const double t54 = t52 - t53;
    const double t55 = c7*t15;
    const double t56 = s8*t55;
    const double t57 = s6*s8;
    const double t58 = s7*t57;
    const double t59 = c6*c8;
    const double t60 = t58 + t59;
    const double t61 = t27*t54 + t31*t60 + t56;
    const double t62 = c9*t33 - s9*t61;
    const double t63 = -p[2]*t62;
    const double t64 = t35 + t63;
    const double t65 = c7*t22;
    const double t66 = s8*t65;
    const double t67 = t38*t54 + t41*t60 + t66;
    const double t68 = c9*t42 - s9*t67;
    const double t69 = t43 - p[2]*t68;
    const double t70 = c7*t24;
    const double t71 = s8*t70;
    const double t72 = t46*t54 + t48*t60 + t71;
    const double t73 = c9*t49 - s9*t72;
    const double t74 = t50 - p[2]*t73;
    const double t75 = c11*c12;
    const double t76 = c12*s10;
    const double t77 = s11*t76;
    const double t78 = c10*s12;
    const double t79 = t77 - t78;
    const double t80 = s7*t59 + t57;
    const double t81 = s7*t53;
    const double t82 = t81 - t51;
    const double t83 = c8*t55 + t27*t80 + t31*t82;
    const double t84 = c10*c12;
    const double t85 = s10*s12;
    const double t86 = s11*t84 + t85;
    const double t87 = s9*t33;
    const double t88 = c9*t61;
    const double t89 = t87 + t88;
    const double t90 = -(t62*t75 + t79*t83 + t86*t89)*p[3];
    const double t91 = c8*t65 + t38*t80 + t41*t82;
    const double t92 = s9*t42;
    const double t93 = c9*t67;
    const double t94 = t92 + t93;
    const double t95 = c8*t70 + t46*t80 + t48*t82;
    const double t96 = s9*t49;
    const double t97 = c9*t72;
    const double t98 = t96 + t97;
    const double t99 = c14*c14;
    const double t100 = s13*s13;
    const double t101 = t100*t99;
    const double t102 = s14*s14;
    const double t103 = c13*c14;
    const double t104 = 1.0 + t103;
    const double t105 = t104*t104;
    const double t106 = t105 - t101 - t102;
    const double t107 = 1.0/t104;
    const double t108 = 0.5*t107;
    const double t109 = t106*t108;
    const double t110 = -(-c3*s14 - s3*t109)*p[4];
    const double t111 = c3*t109;
    const double t112 = s14*s3;
    const double t113 = c14*s13;
    const double t114 = t20 - t19;
    const double t115 = p[0]*t114;
    const double t116 = 1.0/t7;
    const double t117 = t116*t24;
    const double t118 = 0.5*t117;
    const double t119 = s4*t3;
    const double t120 = 2.0*c4*t119;
    const double t121 = c5*t6;
    const double t122 = -2.0*s4*t121;
    const double t123 = (t122 - t120)*t11;
    const double t124 = t118*t9 + t123;
    const double t125 = p[0]*t124;
    const double t126 = -s3*t125;
    const double t127 = s5*t116;
    const double t128 = c4*t127;
    const double t129 = 0.5*t128;
    const double t130 = 2.0*s5;
    const double t131 = c5*t130;
    const double t132 = -t131;
    const double t133 = t131*t2;
    const double t134 = -c4*t130*t6;
    const double t135 = t133 + t134;
    const double t136 = (t132 + t135)*t11 + t129*t9;
    const double t137 = c4*t0;
    const double t138 = t10*t137;
    const double t139 = (t137 - t121)*t10;
    const double t140 = t139 - t138;
    const double t141 = c3*t140 - s3*t136;
    const double t142 = p[0]*t141;
    const double t143 = c3*t125;
    const double t144 = c3*t136 + s3*t140;
    const double t145 = p[0]*t144;
    const double t146 = t10*t4;
    const double t147 = (t4 - c4*t121)*t10;
    const double t148 = t146 - t147;
    const double t149 = p[0]*t148;
    const double t150 = s4*s5;
    const double t151 = t150*t5;
    const double t152 = t10*t151;
    const double t153 = (t150*t6 + t151)*t10;
    const double t154 = t152 - t153;
    const double t155 = p[0]*t154;
    const double t156 = t36 - t37;
    const double t157 = t14 - t40;
    const double t158 = t156*t28 + t157*t32 - s7*t114;
    const double t159 = t115 - p[1]*t158;
    const double t160 = s7*t124;
    const double t161 = t147 - t146;
    const double t162 = t127*t4 + t47*t5;
    const double t163 = c3*t162 - s3*t161;
    const double t164 = 0.5*t30;
    const double t165 = (t120 + t122)*t11 + t117*t164;
    const double t166 = c3*t165;
    const double t167 = s3*t160 + t163*t28 + t166*t32;
    const double t168 = t126 - p[1]*t167;
    const double t169 = t153 - t152;
    const double t170 = s4*t0;
    const double t171 = (t119 - t170)*t10 + t116*t170*t5;
    const double t172 = c3*t171 - s3*t169;
    const double t173 = t138 - t139;
    const double t174 = (t132 + t134 - t133)*t11 + t128*t164;
    const double t175 = c3*t174 - s3*t173;
    const double t176 = t172*t28 + t175*t32 - s7*t141;
    const double t177 = t142 - p[1]*t176;
    const double t178 = t28*t31 - t27*t32;
    const double t179 = -p[1]*t178;
    const double t180 = c6*s7;
    const double t181 = s6*s7;
    const double t182 = -t180*t27 - t181*t31 - t55;
    const double t183 = -p[1]*t182;
    const double t184 = t16 + t34;
    const double t185 = c3*t161 + s3*t162;
    const double t186 = s3*t165;
    const double t187 = t185*t28 + t186*t32 - c3*t160;
    const double t188 = t143 - p[1]*t187;
    const double t189 = c3*t169 + s3*t171;
    const double t190 = c3*t173 + s3*t174;
    const double t191 = t189*t28 + t190*t32 - s7*t144;
    const double t192 = t145 - p[1]*t191;
    const double t193 = t28*t41 - t32*t38;
    const double t194 = -p[1]*t193;
    const double t195 = -t180*t38 - t181*t41 - t65;
    const double t196 = -p[1]*t195;
    const double t197 = t118*t45 + t123;
    const double t198 = t162*t32 + t197*t28 - s7*t148;
    const double t199 = t149 - p[1]*t198;
    const double t200 = (t131 + t135)*t11 + t129*t45;
    const double t201 = t171*t32 + t200*t28 - s7*t154;
    const double t202 = t155 - p[1]*t201;
    const double t203 = t47*t70;
    const double t204 = c6*t203 - t32*t46;
    const double t205 = -p[1]*t204;
    const double t206 = -s6*t44*t47 - t180*t46 - t70;
    const double t207 = -p[1]*t206;
    const double t208 = c7*t114;
    const double t209 = s8*t208 + t156*t54 + t157*t60;
    const double t210 = c9*t158 - s9*t209;
    const double t211 = t159 - p[2]*t210;
    const double t212 = c7*s8;
    const double t213 = t124*t212;
    const double t214 = t163*t54 + t166*t60 - s3*t213;
    const double t215 = c9*t167 - s9*t214;
    const double t216 = t168 - p[2]*t215;
    const double t217 = t141*t212 + t172*t54 + t175*t60;
    const double t218 = c9*t176 - s9*t217;
    const double t219 = t177 - p[2]*t218;
    const double t220 = -t58 - t59;
    const double t221 = t220*t27 + t31*t54;
    const double t222 = c9*t178 - s9*t221;
    const double t223 = t179 - p[2]*t222;
    const double t224 = c7*t51;
    const double t225 = c7*t31;
    const double t226 = t224*t27 + t225*t57 - s8*t29;
    const double t227 = c9*t182 - s9*t226;
    const double t228 = t183 - p[2]*t227;
    const double t229 = p[2]*s9;
    const double t230 = t229*t83;
    const double t231 = -t87 - t88;
    const double t232 = -p[2]*t231;
    const double t233 = t184 + t63;
    const double t234 = c3*t213 + t185*t54 + t186*t60;
    const double t235 = c9*t187 - s9*t234;
    const double t236 = t188 - p[2]*t235;
    const double t237 = t144*t212 + t189*t54 + t190*t60;
    const double t238 = c9*t191 - s9*t237;
    const double t239 = t192 - p[2]*t238;
    const double t240 = t220*t38 + t41*t54;
    const double t241 = c9*t193 - s9*t240;
    const double t242 = t194 - p[2]*t241;
    const double t243 = c7*t41;
    const double t244 = t224*t38 + t243*t57 - s8*t39;
    const double t245 = c9*t195 - s9*t244;
    const double t246 = t196 - p[2]*t245;
    const double t247 = t229*t91;
    const double t248 = -t92 - t93;
    const double t249 = -p[2]*t248;
    const double t250 = t148*t212 + t162*t60 + t197*t54;
    const double t251 = c9*t198 - s9*t250;
    const double t252 = t199 - p[2]*t251;
    const double t253 = t154*t212 + t171*t60 + t200*t54;
    const double t254 = c9*t201 - s9*t253;
    const double t255 = t202 - p[2]*t254;
    const double t256 = t220*t46 + t48*t54;
    const double t257 = c9*t204 - s9*t256;
    const double t258 = t205 - p[2]*t257;
    const double t259 = t203*t57 + t224*t46 - s8*t44;
    const double t260 = c9*t206 - s9*t259;
    const double t261 = t207 - p[2]*t260;
    const double t262 = t229*t95;
    const double t263 = -t96 - t97;
    const double t264 = -p[2]*t263;
    const double t265 = c7*c8;
    const double t266 = t124*t265;
    const double t267 = t51 - t81;
    const double t268 = c7*t59;
    const double t269 = s9*t75;
    const double t270 = t53 - t52;
    const double t271 = t83*t86;
    const double t272 = t78 - t77;
    const double t273 = c12*s11;
    const double t274 = c11*t76;
    const double t275 = c11*t84;
    const double t276 = c11*s12;
    const double t277 = -s11*t85 - t84;
    const double t278 = t76 - s11*t78;
    const double t279 = t86*t91;
    const double t280 = t86*t95;
    const double t281 = 0.5*t106/t105;
    const double t282 = 2.0*s13;
    const double t283 = c14*t104;
    const double t284 = ((-c13*t282*t99 - t282*t283)*t108 + t113*t281)*p[4];
    const double t285 = 2.0*c14*s14;
    const double t286 = s14*t104;
    const double t287 = (t100*t285 - 2.0*c13*t286 - t285)*t108 + c13*s14*t281;
    const double t288 = c13*t102;
    const double t289 = (t288 - t283)*t107 - t107*t288;
    const double t290 = s13*s14*t103;
    out[0] = t17;
    out[1] = t23;
    out[2] = t25;
    out[3] = t35;
    out[4] = t43;
    out[5] = t50;
    out[6] = t64;
    out[7] = t69;
    out[8] = t74;
    out[9] = t64 + t90;
    out[10] = t69 - (t68*t75 + t79*t91 + t86*t94)*p[3];
    out[11] = t74 - (t73*t75 + t79*t95 + t86*t98)*p[3];
    out[12] = q[0] + t110;
    out[13] = q[1] - (t111 - t112)*p[4];
    out[14] = q[2] - p[4]*t113;
    out[24] = 1.0;
    out[27] = t115;
    out[28] = t126;
    out[29] = t142;
    out[47] = 1.0;
    out[49] = t16;
    out[50] = t143;
    out[51] = t145;
    out[70] = 1.0;
    out[72] = t149;
    out[73] = t155;
    out[90] = 1.0;
    out[93] = t159;
    out[94] = t168;
    out[95] = t177;
    out[96] = t179;
    out[97] = t183;
    out[113] = 1.0;
    out[115] = t184;
    out[116] = t188;
    out[117] = t192;
    out[118] = t194;
    out[119] = t196;
    out[136] = 1.0;
    out[138] = t199;
    out[139] = t202;
    out[140] = t205;
    out[141] = t207;
    out[156] = 1.0;
    out[159] = t211;
    out[160] = t216;
    out[161] = t219;
    out[162] = t223;
    out[163] = t228;
    out[164] = t230;
    out[165] = t232;
    out[179] = 1.0;
    out[181] = t233;
    out[182] = t236;
    out[183] = t239;
    out[184] = t242;
    out[185] = t246;
    out[186] = t247;
    out[187] = t249;
    out[202] = 1.0;
    out[204] = t252;
    out[205] = t255;
    out[206] = t258;
    out[207] = t261;
    out[208] = t262;
    out[209] = t264;
    out[222] = 1.0;
    out[225] = t211 - ((c8*t208 + t156*t80 + t157*t82)*t79 + (c9*t209 + s9*t158)*t86 + t210*t75)*p[3];
    out[226] = t216 - ((c9*t214 + s9*t167)*t86 + (t163*t80 + t166*t82 - s3*t266)*t79 + t215*t75)*p[3];
    out[227] = t219 - ((c9*t217 + s9*t176)*t86 + (t141*t265 + t172*t80 + t175*t82)*t79 + t218*t75)*p[3];
    out[228] = t223 - ((c9*t221 + s9*t178)*t86 + (t267*t27 + t31*t80)*t79 + t222*t75)*p[3];
    out[229] = t228 - ((c9*t226 + s9*t182)*t86 + (t225*t53 + t268*t27 - c8*t29)*t79 + t227*t75)*p[3];
    out[230] = t230 - ((t220*t31 + t27*t270 - t56)*t79 + c9*t271 - t269*t83)*p[3];
    out[231] = t232 - (t231*t75 + t62*t86)*p[3];
    out[232] = -(t271 + t272*t89)*p[3];
    out[233] = -(t274*t83 + t275*t89 - t273*t62)*p[3];
    out[234] = -(t277*t83 + t278*t89 - t276*t62)*p[3];
    out[245] = 1.0;
    out[247] = t233 + t90;
    out[248] = t236 - ((c3*t266 + t185*t80 + t186*t82)*t79 + (c9*t234 + s9*t187)*t86 + t235*t75)*p[3];
    out[249] = t239 - ((c9*t237 + s9*t191)*t86 + (t144*t265 + t189*t80 + t190*t82)*t79 + t238*t75)*p[3];
    out[250] = t242 - ((c9*t240 + s9*t193)*t86 + (t267*t38 + t41*t80)*t79 + t241*t75)*p[3];
    out[251] = t246 - ((c9*t244 + s9*t195)*t86 + (t243*t53 + t268*t38 - c8*t39)*t79 + t245*t75)*p[3];
    out[252] = t247 - ((t220*t41 + t270*t38 - t66)*t79 + c9*t279 - t269*t91)*p[3];
    out[253] = t249 - (t248*t75 + t68*t86)*p[3];
    out[254] = -(t272*t94 + t279)*p[3];
    out[255] = -(t274*t91 + t275*t94 - t273*t68)*p[3];
    out[256] = -(t277*t91 + t278*t94 - t276*t68)*p[3];
    out[268] = 1.0;
    out[270] = t252 - ((c9*t250 + s9*t198)*t86 + (t148*t265 + t162*t82 + t197*t80)*t79 + t251*t75)*p[3];
    out[271] = t255 - ((c9*t253 + s9*t201)*t86 + (t154*t265 + t171*t82 + t200*t80)*t79 + t254*t75)*p[3];
    out[272] = t258 - ((c9*t256 + s9*t204)*t86 + (t267*t46 + t48*t80)*t79 + t257*t75)*p[3];
    out[273] = t261 - ((c9*t259 + s9*t206)*t86 + (t203*t53 + t268*t46 - c8*t44)*t79 + t260*t75)*p[3];
    out[274] = t262 - ((t220*t48 + t270*t46 - t71)*t79 + c9*t280 - t269*t95)*p[3];
    out[275] = t264 - (t263*t75 + t73*t86)*p[3];
    out[276] = -(t272*t98 + t280)*p[3];
    out[277] = -(t274*t95 + t275*t98 - t273*t73)*p[3];
    out[278] = -(t277*t95 + t278*t98 - t276*t73)*p[3];
    out[288] = 1.0;
    out[291] = -(t112 - t111)*p[4];
    out[301] = s3*t284;
    out[302] = -(c3*t289 - s3*t287)*p[4];
    out[311] = 1.0;
    out[313] = t110;
    out[323] = -c3*t284;
    out[324] = -(c3*t287 + s3*t289)*p[4];
    out[334] = 1.0;
    out[345] = -(t101*t107 - (t101 - c13*t283)*t107)*p[4];
    out[346] = -(t107*t290 - (s13*t286 + t290)*t107)*p[4];
    (void)q;
    (void)p;
    (void)out;
}

/* 856 operations */
static void k_markers_jacobian_1(const double *restrict q, const double *restrict p, double *restrict out)
{
    const double c3 = cos(q[3]);
    const double s3 = sin(q[3]);
    const double c13 = cos(q[13]);
    const double s13 = sin(q[13]);
    const double c14 = cos(q[14]);
    const double s14 = sin(q[14]);
    const double c15 = cos(q[15]);
    const double s15 = sin(q[15]);
    const double c16 = cos(q[16]);
    const double s16 = sin(q[16]);
    const double c17 = cos(q[17]);
    const double s17 = sin(q[17]);
    const double c18 = cos(q[18]);
    const double s18 = sin(q[18]);
    const double c19 = cos(q[19]);
    const double s19 = sin(q[19]);
    const double c20 = cos(q[20]);
    const double s20 = sin(q[20]);
    const double c21 = cos(q[21]);
    const double s21 = sin(q[21]);
    const double t0 = c14*s13;
    const double t1 = c3*s14;
    const double t2 = c13*c14;
    const double t3 = 1.0 + t2;
    const double t4 = 1.0/t3;
    const double t5 = t0*t4;
    const double t6 = s3*t0 + t1*t5;
    const double t7 = c15*c16;
    const double t8 = s14*s14;
    const double t9 = -t8;
    const double t10 = c14*c14;
    const double t11 = s13*s13;
    const double t12 = t10*t11;
    const double t13 = t3*t3;
    const double t14 = t13 - t12;
    const double t15 = t14 + t9;
    const double t16 = 0.5*t4;
    const double t17 = s3*t16;
    const double t18 = -t1;
    const double t19 = t18 - t15*t17;
    const double t20 = s16*t19;
    const double t21 = s14*s3;
    const double t22 = -t21;
    const double t23 = t12 + t13 + t9;
    const double t24 = c3*t16;
    const double t25 = t22 + t23*t24;
    const double t26 = c16*s15;
    const double t27 = t25*t26 + t6*t7 - t20;
    const double t28 = -p[4]*t19 - p[5]*t27;
    const double t29 = q[0] + t28;
    const double t30 = t15*t24;
    const double t31 = t22 + t30;
    const double t32 = s16*t31;
    const double t33 = c3*t0;
    const double t34 = t21*t5;
    const double t35 = t34 - t33;
    const double t36 = c15*t35;
    const double t37 = t17*t23;
    const double t38 = t1 + t37;
    const double t39 = c16*t36 + t26*t38 - t32;
    const double t40 = q[1] - p[4]*t31 - p[5]*t39;
    const double t41 = t14 + t8;
    const double t42 = t16*t41;
    const double t43 = s16*t0;
    const double t44 = s14*t5;
    const double t45 = t26*t44 + t42*t7 - t43;
    const double t46 = q[2] - p[4]*t0 - p[5]*t45;
    const double t47 = c15*s17;
    const double t48 = s16*t47;
    const double t49 = c17*s15;
    const double t50 = t48 - t49;
    const double t51 = c16*t19;
    const double t52 = s17*t51;
    const double t53 = s15*s17;
    const double t54 = s16*t53;
    const double t55 = c15*c17;
    const double t56 = t54 + t55;
    const double t57 = t25*t56 + t50*t6 + t52;
    const double t58 = c18*t27 - s18*t57;
    const double t59 = -p[6]*t58;
    const double t60 = t29 + t59;
    const double t61 = c16*t31;
    const double t62 = s17*t61;
    const double t63 = t35*t50 + t38*t56 + t62;
    const double t64 = c18*t39 - s18*t63;
    const double t65 = t40 - p[6]*t64;
    const double t66 = c16*s17;
    const double t67 = t0*t66;
    const double t68 = t42*t50 + t44*t56 + t67;
    const double t69 = c18*t45 - s18*t68;
    const double t70 = t46 - p[6]*t69;
    const double t71 = c20*c21;
    const double t72 = c21*s19;
    const double t73 = s20*t72;
    const double t74 = c19*s21;
    const double t75 = t73 - t74;
    const double t76 = s16*t55 + t53;
    const double t77 = s16*t49;
    const double t78 = t77 - t47;
    const double t79 = c17*t51 + t25*t78 + t6*t76;
    const double t80 = c19*c21;
    const double t81 = s19*s21;
    const double t82 = s20*t80 + t81;
    const double t83 = s18*t27;
    const double t84 = c18*t57;
    const double t85 = t83 + t84;
    const double t86 = -(t58*t71 + t75*t79 + t82*t85)*p[7];
    const double t87 = c17*t61 + t35*t76 + t38*t78;
    const double t88 = s18*t39;
    const double t89 = c18*t63;
    const double t90 = t88 + t89;
    const double t91 = c16*c17;
    const double t92 = t0*t91 + t42*t76 + t44*t78;
    const double t93 = s18*t45;
    const double t94 = c18*t68;
    const double t95 = t93 + t94;
    const double t96 = t21 - t30;
    const double t97 = t33 - t34;
    const double t98 = t18 - t37;
    const double t99 = t26*t98 + t7*t97 - s16*t96;
    const double t100 = -p[4]*t96 - p[5]*t99;
    const double t101 = t12*t4;
    const double t102 = c14*t3;
    const double t103 = (t12 - c13*t102)*t4;
    const double t104 = t103 - t101;
    const double t105 = 1.0/t13;
    const double t106 = s14*t105;
    const double t107 = s14*t2;
    const double t108 = t107*t4;
    const double t109 = t106*t12 + t108;
    const double t110 = c3*t109 - s3*t104;
    const double t111 = t0*t105;
    const double t112 = 0.5*t111;
    const double t113 = s13*t10;
    const double t114 = 2.0*c13;
    const double t115 = t113*t114;
    const double t116 = -2.0*s13*t102;
    const double t117 = (t116 - t115)*t16;
    const double t118 = t112*t15 + t117;
    const double t119 = s16*t118;
    const double t120 = (t115 + t116)*t16 + t112*t23;
    const double t121 = t120*t26;
    const double t122 = c3*t121 + s3*t119 + t110*t7;
    const double t123 = p[4]*t118;
    const double t124 = s3*t123 - p[5]*t122;
    const double t125 = s13*t108;
    const double t126 = s14*t3;
    const double t127 = (s13*t107 + s13*t126)*t4;
    const double t128 = t127 - t125;
    const double t129 = c13*t8;
    const double t130 = (t113 - s13*t8)*t4 + t111*t129;
    const double t131 = c3*t130 - s3*t128;
    const double t132 = 0.5*c13*t106;
    const double t133 = 2.0*c14*s14;
    const double t134 = t11*t133;
    const double t135 = -t114*t126;
    const double t136 = t135 - t133;
    const double t137 = (t134 + t136)*t16 + t132*t15;
    const double t138 = t129*t4;
    const double t139 = (t129 - t102)*t4;
    const double t140 = t139 - t138;
    const double t141 = c3*t140 - s3*t137;
    const double t142 = t138 - t139;
    const double t143 = (t136 - t134)*t16 + t132*t23;
    const double t144 = c3*t143 - s3*t142;
    const double t145 = t131*t7 + t144*t26 - s16*t141;
    const double t146 = -p[4]*t141 - p[5]*t145;
    const double t147 = t25*t7 - t26*t6;
    const double t148 = -p[5]*t147;
    const double t149 = c15*s16;
    const double t150 = s15*s16;
    const double t151 = -t149*t6 - t150*t25 - t51;
    const double t152 = -p[5]*t151;
    const double t153 = c3*t104 + s3*t109;
    const double t154 = s3*t121 + t153*t7 - c3*t119;
    const double t155 = -c3*t123 - p[5]*t154;
    const double t156 = c3*t128 + s3*t130;
    const double t157 = c3*t137 + s3*t140;
    const double t158 = c3*t142 + s3*t143;
    const double t159 = t156*t7 + t158*t26 - s16*t157;
    const double t160 = -p[4]*t157 - p[5]*t159;
    const double t161 = t38*t7 - t26*t35;
    const double t162 = -p[5]*t161;
    const double t163 = -s16*t36 - t150*t38 - t61;
    const double t164 = -p[5]*t163;
    const double t165 = t112*t41 + t117;
    const double t166 = t101 - t103;
    const double t167 = t109*t26 + t165*t7 - s16*t166;
    const double t168 = -p[4]*t166 - p[5]*t167;
    const double t169 = (t133 + t134 + t135)*t16 + t132*t41;
    const double t170 = t125 - t127;
    const double t171 = t130*t26 + t169*t7 - s16*t170;
    const double t172 = -p[4]*t170 - p[5]*t171;
    const double t173 = t44*t7 - t26*t42;
    const double t174 = -p[5]*t173;
    const double t175 = c16*t0;
    const double t176 = -t149*t42 - t150*t44 - t175;
    const double t177 = -p[5]*t176;
    const double t178 = t50*t97 + t56*t98 + t66*t96;
    const double t179 = c18*t99 - s18*t178;
    const double t180 = t100 - p[6]*t179;
    const double t181 = s3*t118;
    const double t182 = t120*t56;
    const double t183 = c3*t182 + t110*t50 - t181*t66;
    const double t184 = c18*t122 - s18*t183;
    const double t185 = t124 - p[6]*t184;
    const double t186 = t131*t50 + t141*t66 + t144*t56;
    const double t187 = c18*t145 - s18*t186;
    const double t188 = t146 - p[6]*t187;
    const double t189 = -t54 - t55;
    const double t190 = t189*t6 + t25*t50;
    const double t191 = c18*t147 - s18*t190;
    const double t192 = t148 - p[6]*t191;
    const double t193 = c16*t6;
    const double t194 = c16*t53;
    const double t195 = t193*t47 + t194*t25 - s17*t20;
    const double t196 = c18*t151 - s18*t195;
    const double t197 = t152 - p[6]*t196;
    const double t198 = p[6]*s18;
    const double t199 = t198*t79;
    const double t200 = -t83 - t84;
    const double t201 = -p[6]*t200;
    const double t202 = t28 + t59;
    const double t203 = c3*t118;
    const double t204 = s3*t182 + t153*t50 + t203*t66;
    const double t205 = c18*t154 - s18*t204;
    const double t206 = t155 - p[6]*t205;
    const double t207 = t156*t50 + t157*t66 + t158*t56;
    const double t208 = c18*t159 - s18*t207;
    const double t209 = t160 - p[6]*t208;
    const double t210 = t189*t35 + t38*t50;
    const double t211 = c18*t161 - s18*t210;
    const double t212 = t162 - p[6]*t211;
    const double t213 = c16*t35;
    const double t214 = t194*t38 + t213*t47 - s17*t32;
    const double t215 = c18*t163 - s18*t214;
    const double t216 = t164 - p[6]*t215;
    const double t217 = t198*t87;
    const double t218 = -t88 - t89;
    const double t219 = -p[6]*t218;
    const double t220 = t109*t56 + t165*t50 + t166*t66;
    const double t221 = c18*t167 - s18*t220;
    const double t222 = t168 - p[6]*t221;
    const double t223 = t130*t56 + t169*t50 + t170*t66;
    const double t224 = c18*t171 - s18*t223;
    const double t225 = t172 - p[6]*t224;
    const double t226 = t189*t42 + t44*t50;
    const double t227 = c18*t173 - s18*t226;
    const double t228 = t174 - p[6]*t227;
    const double t229 = c16*t42;
    const double t230 = s14*t175*t4;
    const double t231 = t229*t47 + t230*t53 - s17*t43;
    const double t232 = c18*t176 - s18*t231;
    const double t233 = t177 - p[6]*t232;
    const double t234 = t198*t92;
    const double t235 = -t93 - t94;
    const double t236 = -p[6]*t235;
    const double t237 = t120*t78;
    const double t238 = t47 - t77;
    const double t239 = c16*t49;
    const double t240 = s18*t71;
    const double t241 = t49 - t48;
    const double t242 = t79*t82;
    const double t243 = t74 - t73;
    const double t244 = c21*s20;
    const double t245 = c20*t72;
    const double t246 = c20*t80;
    const double t247 = c20*s21;
    const double t248 = -s20*t81 - t80;
    const double t249 = t72 - s20*t74;
    const double t250 = t82*t87;
    const double t251 = t82*t92;
    out[15] = t29;
    out[16] = t40;
    out[17] = t46;
    out[18] = t60;
    out[19] = t65;
    out[20] = t70;
    out[21] = t60 + t86;
    out[22] = t65 - (t64*t71 + t75*t87 + t82*t90)*p[7];
    out[23] = t70 - (t69*t71 + t75*t92 + t82*t95)*p[7];
    out[354] = 1.0;
    out[357] = t100;
    out[367] = t124;
    out[368] = t146;
    out[369] = t148;
    out[370] = t152;
    out[377] = 1.0;
    out[379] = t28;
    out[389] = t155;
    out[390] = t160;
    out[391] = t162;
    out[392] = t164;
    out[400] = 1.0;
    out[411] = t168;
    out[412] = t172;
    out[413] = t174;
    out[414] = t177;
    out[420] = 1.0;
    out[423] = t180;
    out[433] = t185;
    out[434] = t188;
    out[435] = t192;
    out[436] = t197;
    out[437] = t199;
    out[438] = t201;
    out[443] = 1.0;
    out[445] = t202;
    out[455] = t206;
    out[456] = t209;
    out[457] = t212;
    out[458] = t216;
    out[459] = t217;
    out[460] = t219;
    out[466] = 1.0;
    out[477] = t222;
    out[478] = t225;
    out[479] = t228;
    out[480] = t233;
    out[481] = t234;
    out[482] = t236;
    out[486] = 1.0;
    out[489] = t180 - ((c18*t178 + s18*t99)*t82 + (t76*t97 + t78*t98 + t91*t96)*t75 + t179*t71)*p[7];
    out[499] = t185 - ((c18*t183 + s18*t122)*t82 + (c3*t237 + t110*t76 - t181*t91)*t75 + t184*t71)*p[7];
    out[500] = t188 - ((c18*t186 + s18*t145)*t82 + (t131*t76 + t141*t91 + t144*t78)*t75 + t187*t71)*p[7];
    out[501] = t192 - ((c18*t190 + s18*t147)*t82 + (t238*t6 + t25*t76)*t75 + t191*t71)*p[7];
    out[502] = t197 - ((c18*t195 + s18*t151)*t82 + (t193*t55 + t239*t25 - c17*t20)*t75 + t196*t71)*p[7];
    out[503] = t199 - ((t189*t25 + t241*t6 - t52)*t75 + c18*t242 - t240*t79)*p[7];
    out[504] = t201 - (t200*t71 + t58*t82)*p[7];
    out[505] = -(t242 + t243*t85)*p[7];
    out[506] = -(t245*t79 + t246*t85 - t244*t58)*p[7];
    out[507] = -(t248*t79 + t249*t85 - t247*t58)*p[7];
    out[509] = 1.0;
    out[511] = t202 + t86;
    out[521] = t206 - ((c18*t204 + s18*t154)*t82 + (s3*t237 + t153*t76 + t203*t91)*t75 + t205*t71)*p[7];
    out[522] = t209 - ((c18*t207 + s18*t159)*t82 + (t156*t76 + t157*t91 + t158*t78)*t75 + t208*t71)*p[7];
    out[523] = t212 - ((c18*t210 + s18*t161)*t82 + (t238*t35 + t38*t76)*t75 + t211*t71)*p[7];
    out[524] = t216 - ((c18*t214 + s18*t163)*t82 + (t213*t55 + t239*t38 - c17*t32)*t75 + t215*t71)*p[7];
    out[525] = t217 - ((t189*t38 + t241*t35 - t62)*t75 + c18*t250 - t240*t87)*p[7];
    out[526] = t219 - (t218*t71 + t64*t82)*p[7];
    out[527] = -(t243*t90 + t250)*p[7];
    out[528] = -(t245*t87 + t246*t90 - t244*t64)*p[7];
    out[529] = -(t248*t87 + t249*t90 - t247*t64)*p[7];
    out[532] = 1.0;
    out[543] = t222 - ((c18*t220 + s18*t167)*t82 + (t109*t78 + t165*t76 + t166*t91)*t75 + t221*t71)*p[7];
    out[544] = t225 - ((c18*t223 + s18*t171)*t82 + (t130*t78 + t169*t76 + t170*t91)*t75 + t224*t71)*p[7];
    out[545] = t228 - ((c18*t226 + s18*t173)*t82 + (t238*t42 + t44*t76)*t75 + t227*t71)*p[7];
    out[546] = t233 - ((c18*t231 + s18*t176)*t82 + (t229*t55 + t230*t49 - c17*t43)*t75 + t232*t71)*p[7];
    out[547] = t234 - ((t189*t44 + t241*t42 - t67)*t75 + c18*t251 - t240*t92)*p[7];
    out[548] = t236 - (t235*t71 + t69*t82)*p[7];
    out[549] = -(t243*t95 + t251)*p[7];
    out[550] = -(t245*t92 + t246*t95 - t244*t69)*p[7];
    out[551] = -(t248*t92 + t249*t95 - t247*t69)*p[7];
    (void)q;
    (void)p;
    (void)out;
}

/* 197 operations */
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
    const double c10 = cos(q[10]);
    const double s10 = sin(q[10]);
    const double c11 = cos(q[11]);
    const double s11 = sin(q[11]);
    const double c12 = cos(q[12]);
    const double s12 = sin(q[12]);
    const double c13 = cos(q[13]);
    const double s13 = sin(q[13]);
    const double c14 = cos(q[14]);
    const double s14 = sin(q[14]);
    const double t0 = s5*s5;
    const double t1 = -t0;
    const double t2 = c5*c5*s4*s4;
    const double t3 = 1.0 + c4*c5;
    const double t4 = t3*t3;
    const double t5 = t4 - t2;
    const double t6 = t1 + t5;
    const double t7 = 1.0/t3;
    const double t8 = 0.5*t7;
    const double t9 = s3*t8;
    const double t10 = c3*s5;
    const double t11 = -t10 - t6*t9;
    const double t12 = c3*t8;
    const double t13 = s3*s5;
    const double t14 = -t13;
    const double t15 = t12*t6 + t14;
    const double t16 = c5*s4;
    const double t17 = t16*t7;
    const double t18 = s3*t16 + t10*t17;
    const double t19 = c6*c7;
    const double t20 = t1 + t2 + t4;
    const double t21 = t12*t20 + t14;
    const double t22 = c7*s6;
    const double t23 = t18*t19 + t21*t22 - s7*t11;
    const double t24 = -t23;
    const double t25 = t13*t17 - c3*t16;
    const double t26 = t10 + t20*t9;
    const double t27 = t19*t25 + t22*t26 - s7*t15;
    const double t28 = -t27;
    const double t29 = (t0 + t5)*t8;
    const double t30 = s5*t17;
    const double t31 = t19*t29 + t22*t30 - s7*t16;
    const double t32 = -t31;
    const double t33 = c6*s8;
    const double t34 = c8*s6;
    const double t35 = s7*t33 - t34;
    const double t36 = c7*t11;
    const double t37 = s6*s8;
    const double t38 = c6*c8;
    const double t39 = s7*t37 + t38;
    const double t40 = s8*t36 + t18*t35 + t21*t39;
    const double t41 = c9*t23 - s9*t40;
    const double t42 = -t41;
    const double t43 = c7*t15;
    const double t44 = s8*t43 + t25*t35 + t26*t39;
    const double t45 = c9*t27 - s9*t44;
    const double t46 = -t45;
    const double t47 = c7*t16;
    const double t48 = s8*t47 + t29*t35 + t30*t39;
    const double t49 = c9*t31 - s9*t48;
    const double t50 = -t49;
    const double t51 = c11*c12;
    const double t52 = c12*s11;
    const double t53 = s10*t52 - c10*s12;
    const double t54 = s7*t38 + t37;
    const double t55 = s7*t34 - t33;
    const double t56 = c10*t52 + s10*s12;
    const double t57 = 1.0 + c13*c14;
    const double t58 = 0.5*(t57*t57 - c14*c14*s13*s13 - s14*s14)/t57;
    out[0] = t11;
    out[8] = t15;
    out[16] = t16;
    out[24] = t11;
    out[25] = t24;
    out[32] = t15;
    out[33] = t28;
    out[40] = t16;
    out[41] = t32;
    out[48] = t11;
    out[49] = t24;
    out[50] = t42;
    out[56] = t15;
    out[57] = t28;
    out[58] = t46;
    out[64] = t16;
    out[65] = t32;
    out[66] = t50;
    out[72] = t11;
    out[73] = t24;
    out[74] = t42;
    out[75] = -((c8*t36 + t18*t54 + t21*t55)*t53 + (c9*t40 + s9*t23)*t56 + t41*t51);
    out[80] = t15;
    out[81] = t28;
    out[82] = t46;
    out[83] = -((c8*t43 + t25*t54 + t26*t55)*t53 + (c9*t44 + s9*t27)*t56 + t45*t51);
    out[88] = t16;
    out[89] = t32;
    out[90] = t50;
    out[91] = -((c8*t47 + t29*t54 + t30*t55)*t53 + (c9*t48 + s9*t31)*t56 + t49*t51);
    out[100] = -(-c3*s14 - s3*t58);
    out[108] = -(c3*t58 - s14*s3);
    out[116] = -c14*s13;
    (void)q;
    (void)p;
    (void)out;
}

/* 174 operations */
static void k_params_jacobian_1(const double *restrict q, const double *restrict p, double *restrict out)
{
    const double c3 = cos(q[3]);
    const double s3 = sin(q[3]);
    const double c13 = cos(q[13]);
    const double s13 = sin(q[13]);
    const double c14 = cos(q[14]);
    const double s14 = sin(q[14]);
    const double c15 = cos(q[15]);
    const double s15 = sin(q[15]);
    const double c16 = cos(q[16]);
    const double s16 = sin(q[16]);
    const double c17 = cos(q[17]);
    const double s17 = sin(q[17]);
    const double c18 = cos(q[18]);
    const double s18 = sin(q[18]);
    const double c19 = cos(q[19]);
    const double s19 = sin(q[19]);
    const double c20 = cos(q[20]);
    const double s20 = sin(q[20]);
    const double c21 = cos(q[21]);
    const double s21 = sin(q[21]);
    const double t0 = c14*c14*s13*s13;
    const double t1 = -t0;
    const double t2 = s14*s14;
    const double t3 = 1.0 + c13*c14;
    const double t4 = t3*t3;
    const double t5 = t4 - t2;
    const double t6 = t1 + t5;
    const double t7 = 1.0/t3;
    const double t8 = 0.5*t7;
    const double t9 = s3*t8;
    const double t10 = c3*s14;
    const double t11 = -t10 - t6*t9;
    const double t12 = -t11;
    const double t13 = c14*s13;
    const double t14 = t13*t7;
    const double t15 = s3*t13 + t10*t14;
    const double t16 = c15*c16;
    const double t17 = s14*s3;
    const double t18 = -t17;
    const double t19 = t0 + t5;
    const double t20 = c3*t8;
    const double t21 = t18 + t19*t20;
    const double t22 = c16*s15;
    const double t23 = t15*t16 + t21*t22 - s16*t11;
    const double t24 = -t23;
    const double t25 = t18 + t20*t6;
    const double t26 = -t25;
    const double t27 = t14*t17 - c3*t13;
    const double t28 = t10 + t19*t9;
    const double t29 = t16*t27 + t22*t28 - s16*t25;
    const double t30 = -t29;
    const double t31 = -t13;
    const double t32 = (t1 + t2 + t4)*t8;
    const double t33 = s14*t14;
    const double t34 = t16*t32 + t22*t33 - s16*t13;
    const double t35 = -t34;
    const double t36 = c15*s17;
    const double t37 = c17*s15;
    const double t38 = s16*t36 - t37;
    const double t39 = c16*t11;
    const double t40 = s15*s17;
    const double t41 = c15*c17;
    const double t42 = s16*t40 + t41;
    const double t43 = s17*t39 + t15*t38 + t21*t42;
    const double t44 = c18*t23 - s18*t43;
    const double t45 = -t44;
    const double t46 = c16*t25;
    const double t47 = s17*t46 + t27*t38 + t28*t42;
    const double t48 = c18*t29 - s18*t47;
    const double t49 = -t48;
    const double t50 = c16*t13;
    const double t51 = s17*t50 + t32*t38 + t33*t42;
    const double t52 = c18*t34 - s18*t51;
    const double t53 = -t52;
    const double t54 = c20*c21;
    const double t55 = c21*s20;
    const double t56 = s19*t55 - c19*s21;
    const double t57 = s16*t41 + t40;
    const double t58 = s16*t37 - t36;
    const double t59 = c19*t55 + s19*s21;
    out[124] = t12;
    out[125] = t24;
    out[132] = t26;
    out[133] = t30;
    out[140] = t31;
    out[141] = t35;
    out[148] = t12;
    out[149] = t24;
    out[150] = t45;
    out[156] = t26;
    out[157] = t30;
    out[158] = t49;
    out[164] = t31;
    out[165] = t35;
    out[166] = t53;
    out[172] = t12;
    out[173] = t24;
    out[174] = t45;
    out[175] = -((c17*t39 + t15*t57 + t21*t58)*t56 + (c18*t43 + s18*t23)*t59 + t44*t54);
    out[180] = t26;
    out[181] = t30;
    out[182] = t49;
    out[183] = -((c17*t46 + t27*t57 + t28*t58)*t56 + (c18*t47 + s18*t29)*t59 + t48*t54);
    out[188] = t31;
    out[189] = t35;
    out[190] = t53;
    out[191] = -((c17*t50 + t32*t57 + t33*t58)*t56 + (c18*t51 + s18*t34)*t59 + t52*t54);
    (void)q;
    (void)p;
    (void)out;
}

/* 369 operations */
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
    const double c10 = cos(q[10]);
    const double s10 = sin(q[10]);
    const double c11 = cos(q[11]);
    const double s11 = sin(q[11]);
    const double c12 = cos(q[12]);
    const double s12 = sin(q[12]);
    const double c13 = cos(q[13]);
    const double s13 = sin(q[13]);
    const double c14 = cos(q[14]);
    const double s14 = sin(q[14]);
    const double c15 = cos(q[15]);
    const double s15 = sin(q[15]);
    const double c16 = cos(q[16]);
    const double s16 = sin(q[16]);
    const double c17 = cos(q[17]);
    const double s17 = sin(q[17]);
    const double c18 = cos(q[18]);
    const double s18 = sin(q[18]);
    const double c19 = cos(q[19]);
    const double s19 = sin(q[19]);
    const double c20 = cos(q[20]);
    const double s20 = sin(q[20]);
    const double c21 = cos(q[21]);
    const double s21 = sin(q[21]);
    const double t0 = c5*c5*s4*s4;
    const double t1 = -t0;
    const double t2 = s5*s5;
    const double t3 = 1.0 + c4*c5;
    const double t4 = t3*t3;
    const double t5 = t4 - t2;
    const double t6 = t1 + t5;
    const double t7 = 1.0/t3;
    const double t8 = 0.5*t7;
    const double t9 = s3*t8;
    const double t10 = c3*s5;
    const double t11 = -t10 - t6*t9;
    const double t12 = p[0]*t11 + q[0];
    const double t13 = c3*t8;
    const double t14 = s3*s5;
    const double t15 = -t14;
    const double t16 = t13*t6 + t15;
    const double t17 = p[0]*t16 + q[1];
    const double t18 = c5*s4;
    const double t19 = p[0]*t18 + q[2];
    const double t20 = t18*t7;
    const double t21 = s3*t18 + t10*t20;
    const double t22 = c6*c7;
    const double t23 = t0 + t5;
    const double t24 = t13*t23 + t15;
    const double t25 = c7*s6;
    const double t26 = t21*t22 + t24*t25 - s7*t11;
    const double t27 = t12 - p[1]*t26;
    const double t28 = t14*t20 - c3*t18;
    const double t29 = t10 + t23*t9;
    const double t30 = t22*t28 + t25*t29 - s7*t16;
    const double t31 = t17 - p[1]*t30;
    const double t32 = (t1 + t2 + t4)*t8;
    const double t33 = s5*t20;
    const double t34 = t22*t32 + t25*t33 - s7*t18;
    const double t35 = t19 - p[1]*t34;
    const double t36 = c6*s8;
    const double t37 = c8*s6;
    const double t38 = s7*t36 - t37;
    const double t39 = c7*s8;
    const double t40 = s6*s8;
    const double t41 = c6*c8;
    const double t42 = s7*t40 + t41;
    const double t43 = t11*t39 + t21*t38 + t24*t42;
    const double t44 = c9*t26 - s9*t43;
    const double t45 = t27 - p[2]*t44;
    const double t46 = t16*t39 + t28*t38 + t29*t42;
    const double t47 = c9*t30 - s9*t46;
    const double t48 = t31 - p[2]*t47;
    const double t49 = t18*t39 + t32*t38 + t33*t42;
    const double t50 = c9*t34 - s9*t49;
    const double t51 = t35 - p[2]*t50;
    const double t52 = c11*c12;
    const double t53 = c12*s11;
    const double t54 = s10*t53 - c10*s12;
    const double t55 = s7*t41 + t40;
    const double t56 = c7*c8;
    const double t57 = s7*t37 - t36;
    const double t58 = c10*t53 + s10*s12;
    const double t59 = s14*s14;
    const double t60 = -t59;
    const double t61 = c14*c14*s13*s13;
    const double t62 = 1.0 + c13*c14;
    const double t63 = t62*t62;
    const double t64 = t63 - t61;
    const double t65 = t60 + t64;
    const double t66 = 1.0/t62;
    const double t67 = 0.5*t66;
    const double t68 = s3*t67;
    const double t69 = c3*s14;
    const double t70 = -t65*t68 - t69;
    const double t71 = q[0] - p[4]*t70;
    const double t72 = c3*t67;
    const double t73 = s14*s3;
    const double t74 = -t73;
    const double t75 = t65*t72 + t74;
    const double t76 = q[1] - p[4]*t75;
    const double t77 = c14*s13;
    const double t78 = q[2] - p[4]*t77;
    const double t79 = t66*t77;
    const double t80 = s3*t77 + t69*t79;
    const double t81 = c15*c16;
    const double t82 = t60 + t61 + t63;
    const double t83 = t72*t82 + t74;
    const double t84 = c16*s15;
    const double t85 = t80*t81 + t83*t84 - s16*t70;
    const double t86 = t71 - p[5]*t85;
    const double t87 = t73*t79 - c3*t77;
    const double t88 = t68*t82 + t69;
    const double t89 = t81*t87 + t84*t88 - s16*t75;
    const double t90 = t76 - p[5]*t89;
    const double t91 = (t59 + t64)*t67;
    const double t92 = s14*t79;
    const double t93 = t81*t91 + t84*t92 - s16*t77;
    const double t94 = t78 - p[5]*t93;
    const double t95 = c15*s17;
    const double t96 = c17*s15;
    const double t97 = s16*t95 - t96;
    const double t98 = c16*t70;
    const double t99 = s15*s17;
    const double t100 = c15*c17;
    const double t101 = s16*t99 + t100;
    const double t102 = s17*t98 + t101*t83 + t80*t97;
    const double t103 = c18*t85 - s18*t102;
    const double t104 = t86 - p[6]*t103;
    const double t105 = c16*t75;
    const double t106 = s17*t105 + t101*t88 + t87*t97;
    const double t107 = c18*t89 - s18*t106;
    const double t108 = t90 - p[6]*t107;
    const double t109 = c16*t77;
    const double t110 = s17*t109 + t101*t92 + t91*t97;
    const double t111 = c18*t93 - s18*t110;
    const double t112 = t94 - p[6]*t111;
    const double t113 = c20*c21;
    const double t114 = c21*s20;
    const double t115 = s19*t114 - c19*s21;
    const double t116 = s16*t100 + t99;
    const double t117 = s16*t96 - t95;
    const double t118 = c19*t114 + s19*s21;
    out[0] = q[0];
    out[1] = q[1];
    out[2] = q[2];
    out[3] = t12;
    out[4] = t17;
    out[5] = t19;
    out[6] = t27;
    out[7] = t31;
    out[8] = t35;
    out[9] = t45;
    out[10] = t48;
    out[11] = t51;
    out[12] = t45 - ((c9*t43 + s9*t26)*t58 + (t11*t56 + t21*t55 + t24*t57)*t54 + t44*t52)*p[3];
    out[13] = t48 - ((c9*t46 + s9*t30)*t58 + (t16*t56 + t28*t55 + t29*t57)*t54 + t47*t52)*p[3];
    out[14] = t51 - ((c9*t49 + s9*t34)*t58 + (t18*t56 + t32*t55 + t33*t57)*t54 + t50*t52)*p[3];
    out[15] = t71;
    out[16] = t76;
    out[17] = t78;
    out[18] = t86;
    out[19] = t90;
    out[20] = t94;
    out[21] = t104;
    out[22] = t108;
    out[23] = t112;
    out[24] = t104 - ((c17*t98 + t116*t80 + t117*t83)*t115 + (c18*t102 + s18*t85)*t118 + t103*t113)*p[7];
    out[25] = t108 - ((c17*t105 + t116*t87 + t117*t88)*t115 + (c18*t106 + s18*t89)*t118 + t107*t113)*p[7];
    out[26] = t112 - ((c17*t109 + t116*t91 + t117*t92)*t115 + (c18*t110 + s18*t93)*t118 + t111*t113)*p[7];
    (void)q;
    (void)p;
    (void)out;
}

static void one_markers(const double *q, const double *p, double *out)
{
    memset(out, 0, (3 * NM) * sizeof(double)); /* structural zeros; kernels write the rest */
    k_markers_0(q, p, out);
    k_markers_1(q, p, out);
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
    k_markers_jacobian_1(q, p, out);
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
    k_params_jacobian_1(q, p, out);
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
/* 26 operations */
static void chain_m0(const double *restrict D, const double *restrict J, double *restrict H)
{
    memset(H, 0, 2 * NS * sizeof(double));
    H[0] = D[0];
    H[1] = D[1];
    H[2] = D[2];
    H[3] = D[0]*J[3] + D[1]*J[25];
    H[4] = D[0]*J[4] + D[1]*J[26] + D[2]*J[48];
    H[5] = D[0]*J[5] + D[1]*J[27] + D[2]*J[49];
    H[22] = D[3];
    H[23] = D[4];
    H[24] = D[5];
    H[25] = D[3]*J[3] + D[4]*J[25];
    H[26] = D[3]*J[4] + D[4]*J[26] + D[5]*J[48];
    H[27] = D[3]*J[5] + D[4]*J[27] + D[5]*J[49];
    (void)D;
    (void)J;
}

/* 46 operations */
static void chain_m1(const double *restrict D, const double *restrict J, double *restrict H)
{
    memset(H, 0, 2 * NS * sizeof(double));
    H[0] = D[0];
    H[1] = D[1];
    H[2] = D[2];
    H[3] = D[0]*J[3] + D[1]*J[25];
    H[4] = D[0]*J[4] + D[1]*J[26] + D[2]*J[48];
    H[5] = D[0]*J[5] + D[1]*J[27] + D[2]*J[49];
    H[6] = D[0]*J[6] + D[1]*J[28] + D[2]*J[50];
    H[7] = D[0]*J[7] + D[1]*J[29] + D[2]*J[51];
    H[22] = D[3];
    H[23] = D[4];
    H[24] = D[5];
    H[25] = D[3]*J[3] + D[4]*J[25];
    H[26] = D[3]*J[4] + D[4]*J[26] + D[5]*J[48];
    H[27] = D[3]*J[5] + D[4]*J[27] + D[5]*J[49];
    H[28] = D[3]*J[6] + D[4]*J[28] + D[5]*J[50];
    H[29] = D[3]*J[7] + D[4]*J[29] + D[5]*J[51];
    (void)D;
    (void)J;
}

/* 66 operations */
static void chain_m2(const double *restrict D, const double *restrict J, double *restrict H)
{
    memset(H, 0, 2 * NS * sizeof(double));
    H[0] = D[0];
    H[1] = D[1];
    H[2] = D[2];
    H[3] = D[0]*J[3] + D[1]*J[25];
    H[4] = D[0]*J[4] + D[1]*J[26] + D[2]*J[48];
    H[5] = D[0]*J[5] + D[1]*J[27] + D[2]*J[49];
    H[6] = D[0]*J[6] + D[1]*J[28] + D[2]*J[50];
    H[7] = D[0]*J[7] + D[1]*J[29] + D[2]*J[51];
    H[8] = D[0]*J[8] + D[1]*J[30] + D[2]*J[52];
    H[9] = D[0]*J[9] + D[1]*J[31] + D[2]*J[53];
    H[22] = D[3];
    H[23] = D[4];
    H[24] = D[5];
    H[25] = D[3]*J[3] + D[4]*J[25];
    H[26] = D[3]*J[4] + D[4]*J[26] + D[5]*J[48];
    H[27] = D[3]*J[5] + D[4]*J[27] + D[5]*J[49];
    H[28] = D[3]*J[6] + D[4]*J[28] + D[5]*J[50];
    H[29] = D[3]*J[7] + D[4]*J[29] + D[5]*J[51];
    H[30] = D[3]*J[8] + D[4]*J[30] + D[5]*J[52];
    H[31] = D[3]*J[9] + D[4]*J[31] + D[5]*J[53];
    (void)D;
    (void)J;
}

/* 96 operations */
static void chain_m3(const double *restrict D, const double *restrict J, double *restrict H)
{
    memset(H, 0, 2 * NS * sizeof(double));
    H[0] = D[0];
    H[1] = D[1];
    H[2] = D[2];
    H[3] = D[0]*J[3] + D[1]*J[25];
    H[4] = D[0]*J[4] + D[1]*J[26] + D[2]*J[48];
    H[5] = D[0]*J[5] + D[1]*J[27] + D[2]*J[49];
    H[6] = D[0]*J[6] + D[1]*J[28] + D[2]*J[50];
    H[7] = D[0]*J[7] + D[1]*J[29] + D[2]*J[51];
    H[8] = D[0]*J[8] + D[1]*J[30] + D[2]*J[52];
    H[9] = D[0]*J[9] + D[1]*J[31] + D[2]*J[53];
    H[10] = D[0]*J[10] + D[1]*J[32] + D[2]*J[54];
    H[11] = D[0]*J[11] + D[1]*J[33] + D[2]*J[55];
    H[12] = D[0]*J[12] + D[1]*J[34] + D[2]*J[56];
    H[22] = D[3];
    H[23] = D[4];
    H[24] = D[5];
    H[25] = D[3]*J[3] + D[4]*J[25];
    H[26] = D[3]*J[4] + D[4]*J[26] + D[5]*J[48];
    H[27] = D[3]*J[5] + D[4]*J[27] + D[5]*J[49];
    H[28] = D[3]*J[6] + D[4]*J[28] + D[5]*J[50];
    H[29] = D[3]*J[7] + D[4]*J[29] + D[5]*J[51];
    H[30] = D[3]*J[8] + D[4]*J[30] + D[5]*J[52];
    H[31] = D[3]*J[9] + D[4]*J[31] + D[5]*J[53];
    H[32] = D[3]*J[10] + D[4]*J[32] + D[5]*J[54];
    H[33] = D[3]*J[11] + D[4]*J[33] + D[5]*J[55];
    H[34] = D[3]*J[12] + D[4]*J[34] + D[5]*J[56];
    (void)D;
    (void)J;
}

/* 26 operations */
static void chain_m4(const double *restrict D, const double *restrict J, double *restrict H)
{
    memset(H, 0, 2 * NS * sizeof(double));
    H[0] = D[0];
    H[1] = D[1];
    H[2] = D[2];
    H[3] = D[0]*J[3] + D[1]*J[25];
    H[13] = D[0]*J[13] + D[1]*J[35] + D[2]*J[57];
    H[14] = D[0]*J[14] + D[1]*J[36] + D[2]*J[58];
    H[22] = D[3];
    H[23] = D[4];
    H[24] = D[5];
    H[25] = D[3]*J[3] + D[4]*J[25];
    H[35] = D[3]*J[13] + D[4]*J[35] + D[5]*J[57];
    H[36] = D[3]*J[14] + D[4]*J[36] + D[5]*J[58];
    (void)D;
    (void)J;
}

/* 46 operations */
static void chain_m5(const double *restrict D, const double *restrict J, double *restrict H)
{
    memset(H, 0, 2 * NS * sizeof(double));
    H[0] = D[0];
    H[1] = D[1];
    H[2] = D[2];
    H[3] = D[0]*J[3] + D[1]*J[25];
    H[13] = D[0]*J[13] + D[1]*J[35] + D[2]*J[57];
    H[14] = D[0]*J[14] + D[1]*J[36] + D[2]*J[58];
    H[15] = D[0]*J[15] + D[1]*J[37] + D[2]*J[59];
    H[16] = D[0]*J[16] + D[1]*J[38] + D[2]*J[60];
    H[22] = D[3];
    H[23] = D[4];
    H[24] = D[5];
    H[25] = D[3]*J[3] + D[4]*J[25];
    H[35] = D[3]*J[13] + D[4]*J[35] + D[5]*J[57];
    H[36] = D[3]*J[14] + D[4]*J[36] + D[5]*J[58];
    H[37] = D[3]*J[15] + D[4]*J[37] + D[5]*J[59];
    H[38] = D[3]*J[16] + D[4]*J[38] + D[5]*J[60];
    (void)D;
    (void)J;
}

/* 66 operations */
static void chain_m6(const double *restrict D, const double *restrict J, double *restrict H)
{
    memset(H, 0, 2 * NS * sizeof(double));
    H[0] = D[0];
    H[1] = D[1];
    H[2] = D[2];
    H[3] = D[0]*J[3] + D[1]*J[25];
    H[13] = D[0]*J[13] + D[1]*J[35] + D[2]*J[57];
    H[14] = D[0]*J[14] + D[1]*J[36] + D[2]*J[58];
    H[15] = D[0]*J[15] + D[1]*J[37] + D[2]*J[59];
    H[16] = D[0]*J[16] + D[1]*J[38] + D[2]*J[60];
    H[17] = D[0]*J[17] + D[1]*J[39] + D[2]*J[61];
    H[18] = D[0]*J[18] + D[1]*J[40] + D[2]*J[62];
    H[22] = D[3];
    H[23] = D[4];
    H[24] = D[5];
    H[25] = D[3]*J[3] + D[4]*J[25];
    H[35] = D[3]*J[13] + D[4]*J[35] + D[5]*J[57];
    H[36] = D[3]*J[14] + D[4]*J[36] + D[5]*J[58];
    H[37] = D[3]*J[15] + D[4]*J[37] + D[5]*J[59];
    H[38] = D[3]*J[16] + D[4]*J[38] + D[5]*J[60];
    H[39] = D[3]*J[17] + D[4]*J[39] + D[5]*J[61];
    H[40] = D[3]*J[18] + D[4]*J[40] + D[5]*J[62];
    (void)D;
    (void)J;
}

/* 96 operations */
static void chain_m7(const double *restrict D, const double *restrict J, double *restrict H)
{
    memset(H, 0, 2 * NS * sizeof(double));
    H[0] = D[0];
    H[1] = D[1];
    H[2] = D[2];
    H[3] = D[0]*J[3] + D[1]*J[25];
    H[13] = D[0]*J[13] + D[1]*J[35] + D[2]*J[57];
    H[14] = D[0]*J[14] + D[1]*J[36] + D[2]*J[58];
    H[15] = D[0]*J[15] + D[1]*J[37] + D[2]*J[59];
    H[16] = D[0]*J[16] + D[1]*J[38] + D[2]*J[60];
    H[17] = D[0]*J[17] + D[1]*J[39] + D[2]*J[61];
    H[18] = D[0]*J[18] + D[1]*J[40] + D[2]*J[62];
    H[19] = D[0]*J[19] + D[1]*J[41] + D[2]*J[63];
    H[20] = D[0]*J[20] + D[1]*J[42] + D[2]*J[64];
    H[21] = D[0]*J[21] + D[1]*J[43] + D[2]*J[65];
    H[22] = D[3];
    H[23] = D[4];
    H[24] = D[5];
    H[25] = D[3]*J[3] + D[4]*J[25];
    H[35] = D[3]*J[13] + D[4]*J[35] + D[5]*J[57];
    H[36] = D[3]*J[14] + D[4]*J[36] + D[5]*J[58];
    H[37] = D[3]*J[15] + D[4]*J[37] + D[5]*J[59];
    H[38] = D[3]*J[16] + D[4]*J[38] + D[5]*J[60];
    H[39] = D[3]*J[17] + D[4]*J[39] + D[5]*J[61];
    H[40] = D[3]*J[18] + D[4]*J[40] + D[5]*J[62];
    H[41] = D[3]*J[19] + D[4]*J[41] + D[5]*J[63];
    H[42] = D[3]*J[20] + D[4]*J[42] + D[5]*J[64];
    H[43] = D[3]*J[21] + D[4]*J[43] + D[5]*J[65];
    (void)D;
    (void)J;
}

typedef void (*chain_fn)(const double *, const double *, double *);
static const chain_fn chains[8] = { chain_m0, chain_m1, chain_m2, chain_m3, chain_m4, chain_m5, chain_m6, chain_m7,  };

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

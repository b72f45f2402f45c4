/* Generated measurement model two_arms -- generated, do not edit.
 * Source: two_arms (sha256 323fe386d848b8b83ae813fc0c4f1af22bc27778deafeeff9f96f58fa4e64591)
 * Generator: gamodel codegen 0.2.0
 * Regenerate with: gamodel generate two_arms
 * Operation counts (C kernels, after cse): markers 392, markers_jacobian 1699, params_jacobian 358, joints 334
 * Measurement (gam_measure_all, 1 / 2 / 3 cameras): 3183 / 4667 / 6151 operations
 * (markers_jacobian + 134 per projection with its Jacobian + the chain rule per marker).
 *
 * Layouts (row-major, per state): markers (N_MARKER, 3); markers_jacobian: positions (N_MARKER, 3)
 * then d/dq (N_MARKER, 3, N_STATE); params_jacobian (N_MARKER, 3, N_PARAM); joints (N_SEGMENT + 1, 3).
 * Cameras: packed rows fx, fy, cx, cy, k1, k2, p1, p2, k3, R (9, row-major), t (3).
 */
#include <math.h>
#include <string.h>

#define NS 21
#define NP 8
#define NM 8
#define NJ 27
#define N_MJ 528
#define N_PJ 192

static const char model_name[] = "two_arms";

/* 225 operations */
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
    const double c15 = cos(q[15]);
    const double s15 = sin(q[15]);
    const double t0 = q[0] - p[0]*s4;
    const double t1 = c4*c4*s3*s3;
    const double t2 = -t1;
    const double t3 = s4*s4;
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
    const double t15 = (t1 + t6)*t8;
    const double t16 = c5*t13*t14 + c6*s5*t15 + s4*s6;
    const double t17 = t0 - p[1]*t16;
    const double t18 = c6*t11;
    const double t19 = s5*t13;
    const double t20 = t19 - c5*t18 - s6*t9;
    const double t21 = t10 - p[1]*t20;
    const double t22 = (t2 + t3 + t5)*t8;
    const double t23 = c5*c6*t22 + t14*t19 - s6*t11;
    const double t24 = t12 - p[1]*t23;
    const double t25 = c5*s7;
    const double t26 = c7*s5;
    const double t27 = s6*t25 - t26;
    const double t28 = t11*t27;
    const double t29 = s4*t7;
    const double t30 = s5*s7;
    const double t31 = c5*c7;
    const double t32 = s6*t30 + t31;
    const double t33 = t15*t32 + t28*t29 - s7*t13;
    const double t34 = c8*t16 - s8*t33;
    const double t35 = t17 - p[2]*t34;
    const double t36 = c6*t9;
    const double t37 = s4*t32;
    const double t38 = s7*t36 + t37 - t28;
    const double t39 = c8*t20 - s8*t38;
    const double t40 = t21 - p[2]*t39;
    const double t41 = s7*t18 + t14*t37 + t22*t27;
    const double t42 = c8*t23 - s8*t41;
    const double t43 = t24 - p[2]*t42;
    const double t44 = c10*c11;
    const double t45 = c11*s10;
    const double t46 = s9*t45 - c9*s11;
    const double t47 = s6*t31 + t30;
    const double t48 = t11*t47;
    const double t49 = s6*t26 - t25;
    const double t50 = c9*t45 + s11*s9;
    const double t51 = s4*t49;
    const double t52 = p[4]*s13 + q[0];
    const double t53 = c13*c13*s12*s12;
    const double t54 = -t53;
    const double t55 = s13*s13;
    const double t56 = 1.0 + c12*c13;
    const double t57 = t56*t56;
    const double t58 = t57 - t55;
    const double t59 = 1.0/t56;
    const double t60 = 0.5*t59;
    const double t61 = (t54 + t58)*t60;
    const double t62 = q[1] - p[4]*t61;
    const double t63 = c13*s12;
    const double t64 = q[2] - p[4]*t63;
    const double t65 = c14*c15;
    const double t66 = t63*t65;
    const double t67 = c15*s14;
    const double t68 = s13*t67;
    out[0] = t0;
    out[1] = t10;
    out[2] = t12;
    out[3] = t17;
    out[4] = t21;
    out[5] = t24;
    out[6] = t35;
    out[7] = t40;
    out[8] = t43;
    out[9] = t35 - ((c8*t33 + s8*t16)*t50 + (t15*t49 + t29*t48 - c7*t13)*t46 + t34*t44)*p[3];
    out[10] = t40 - ((c7*t36 + t51 - t48)*t46 + (c8*t38 + s8*t20)*t50 + t39*t44)*p[3];
    out[11] = t43 - ((c7*t18 + t14*t51 + t22*t47)*t46 + (c8*t41 + s8*t23)*t50 + t42*t44)*p[3];
    out[12] = t52;
    out[13] = t62;
    out[14] = t64;
    out[15] = t52 - ((t53 + t58)*t60*t67 + s13*s15 + s13*t59*t66)*p[5];
    out[16] = t62 - (t68 - s15*t61 - t66)*p[5];
    out[17] = t64 - ((t54 + t55 + t57)*t60*t65 + t59*t63*t68 - s15*t63)*p[5];
    (void)q;
    (void)p;
    (void)out;
}

/* 167 operations */
static void k_markers_1(const double *restrict q, const double *restrict p, double *restrict out)
{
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
    const double t0 = c15*s13;
    const double t1 = 1.0 + c12*c13;
    const double t2 = 1.0/t1;
    const double t3 = c13*s12;
    const double t4 = t2*t3;
    const double t5 = c13*c13*s12*s12;
    const double t6 = s13*s13;
    const double t7 = -t6;
    const double t8 = t1*t1;
    const double t9 = 0.5*t2;
    const double t10 = (t5 + t7 + t8)*t9;
    const double t11 = c14*t0*t4 + c15*s14*t10 + s13*s15;
    const double t12 = c14*s16;
    const double t13 = c16*s14;
    const double t14 = s15*t12 - t13;
    const double t15 = t14*t3;
    const double t16 = s13*t2;
    const double t17 = s14*s16;
    const double t18 = c14*c16;
    const double t19 = s15*t17 + t18;
    const double t20 = t10*t19 + t15*t16 - s16*t0;
    const double t21 = c17*t11 - s17*t20;
    const double t22 = p[4]*s13 + q[0] - p[5]*t11 - p[6]*t21;
    const double t23 = c15*t3;
    const double t24 = t8 - t5;
    const double t25 = (t24 + t7)*t9;
    const double t26 = s14*t0;
    const double t27 = t26 - c14*t23 - s15*t25;
    const double t28 = c15*t25;
    const double t29 = s13*t19;
    const double t30 = s16*t28 + t29 - t15;
    const double t31 = c17*t27 - s17*t30;
    const double t32 = q[1] - p[4]*t25 - p[5]*t27 - p[6]*t31;
    const double t33 = (t24 + t6)*t9;
    const double t34 = c14*c15*t33 + t26*t4 - s15*t3;
    const double t35 = s16*t23 + t14*t33 + t29*t4;
    const double t36 = c17*t34 - s17*t35;
    const double t37 = q[2] - p[4]*t3 - p[5]*t34 - p[6]*t36;
    const double t38 = c19*c20;
    const double t39 = c20*s19;
    const double t40 = s18*t39 - c18*s20;
    const double t41 = s15*t18 + t17;
    const double t42 = t3*t41;
    const double t43 = s15*t13 - t12;
    const double t44 = c18*t39 + s18*s20;
    const double t45 = s13*t43;
    out[18] = t22;
    out[19] = t32;
    out[20] = t37;
    out[21] = t22 - ((c17*t20 + s17*t11)*t44 + (t10*t43 + t16*t42 - c16*t0)*t40 + t21*t38)*p[7];
    out[22] = t32 - ((c16*t28 + t45 - t42)*t40 + (c17*t30 + s17*t27)*t44 + t31*t38)*p[7];
    out[23] = t37 - ((c16*t23 + t33*t41 + t4*t45)*t40 + (c17*t35 + s17*t34)*t44 + t36*t38)*p[7];
    (void)q;
    (void)p;
    (void)out;
}

/* 956 operations */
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
    const double c15 = cos(q[15]);
    const double s15 = sin(q[15]);
    const double t0 = q[0] - p[0]*s4;
    const double t1 = s4*s4;
    const double t2 = -t1;
    const double t3 = s3*s3;
    const double t4 = c4*c4;
    const double t5 = t3*t4;
    const double t6 = c3*c4;
    const double t7 = 1.0 + t6;
    const double t8 = t7*t7;
    const double t9 = t8 - t5;
    const double t10 = t2 + t9;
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
    const double t23 = t2 + t5 + t8;
    const double t24 = t12*t23;
    const double t25 = t20 + t21 + t22*t24;
    const double t26 = t0 - p[1]*t25;
    const double t27 = c5*c6;
    const double t28 = s6*t13;
    const double t29 = s5*t17;
    const double t30 = t29 - t15*t27 - t28;
    const double t31 = t14 - p[1]*t30;
    const double t32 = s6*t15;
    const double t33 = t1 + t9;
    const double t34 = t12*t33;
    const double t35 = t19*t29;
    const double t36 = t27*t34 + t35 - t32;
    const double t37 = t16 - p[1]*t36;
    const double t38 = c5*s7;
    const double t39 = s6*t38;
    const double t40 = c7*s5;
    const double t41 = t39 - t40;
    const double t42 = s4*t41;
    const double t43 = t19*t42;
    const double t44 = s7*t17;
    const double t45 = s5*s7;
    const double t46 = s6*t45;
    const double t47 = c5*c7;
    const double t48 = t46 + t47;
    const double t49 = t24*t48 + t43 - t44;
    const double t50 = c8*t25 - s8*t49;
    const double t51 = t26 - p[2]*t50;
    const double t52 = c6*t13;
    const double t53 = s7*t52;
    const double t54 = s4*t48;
    const double t55 = t53 + t54 - t15*t41;
    const double t56 = c8*t30 - s8*t55;
    const double t57 = t31 - p[2]*t56;
    const double t58 = c6*t15;
    const double t59 = s7*t58;
    const double t60 = t19*t54 + t34*t41 + t59;
    const double t61 = c8*t36 - s8*t60;
    const double t62 = t37 - p[2]*t61;
    const double t63 = c10*c11;
    const double t64 = c11*s9;
    const double t65 = s10*t64;
    const double t66 = c9*s11;
    const double t67 = t65 - t66;
    const double t68 = s6*t47 + t45;
    const double t69 = s4*t68;
    const double t70 = t19*t69;
    const double t71 = s6*t40;
    const double t72 = t71 - t38;
    const double t73 = t24*t72 + t70 - c7*t17;
    const double t74 = c11*c9;
    const double t75 = s11*s9;
    const double t76 = s10*t74 + t75;
    const double t77 = s8*t25;
    const double t78 = c8*t49;
    const double t79 = t77 + t78;
    const double t80 = s4*t72;
    const double t81 = c7*t52 + t80 - t15*t68;
    const double t82 = s8*t30;
    const double t83 = c8*t55;
    const double t84 = t82 + t83;
    const double t85 = c7*t58 + t19*t80 + t34*t68;
    const double t86 = s8*t36;
    const double t87 = c8*t60;
    const double t88 = t86 + t87;
    const double t89 = p[4]*s13 + q[0];
    const double t90 = s13*s13;
    const double t91 = -t90;
    const double t92 = c13*c13;
    const double t93 = s12*s12;
    const double t94 = t92*t93;
    const double t95 = c12*c13;
    const double t96 = 1.0 + t95;
    const double t97 = t96*t96;
    const double t98 = t97 - t94;
    const double t99 = t91 + t98;
    const double t100 = 1.0/t96;
    const double t101 = 0.5*t100;
    const double t102 = t101*t99;
    const double t103 = q[1] - p[4]*t102;
    const double t104 = c13*s12;
    const double t105 = q[2] - p[4]*t104;
    const double t106 = c15*s13;
    const double t107 = c14*t106;
    const double t108 = t100*t104;
    const double t109 = t107*t108;
    const double t110 = s13*s15;
    const double t111 = t91 + t94 + t97;
    const double t112 = c15*s14;
    const double t113 = t101*t112;
    const double t114 = c14*c15;
    const double t115 = s14*t106;
    const double t116 = t90 + t98;
    const double t117 = t101*t114;
    const double t118 = s15*t104;
    const double t119 = t108*t115;
    const double t120 = c3*t1;
    const double t121 = t11*t120;
    const double t122 = c4*t7;
    const double t123 = (t120 - t122)*t11;
    const double t124 = t123 - t121;
    const double t125 = p[0]*t124;
    const double t126 = 1.0/t8;
    const double t127 = t126*t15;
    const double t128 = 0.5*t127;
    const double t129 = s3*t4;
    const double t130 = 2.0*c3*t129;
    const double t131 = -2.0*s3*t122;
    const double t132 = (t131 - t130)*t12;
    const double t133 = t10*t128 + t132;
    const double t134 = p[0]*t133;
    const double t135 = s4*t126;
    const double t136 = c3*t135;
    const double t137 = 0.5*t136;
    const double t138 = 2.0*s4;
    const double t139 = c4*t138;
    const double t140 = -t139;
    const double t141 = t139*t3;
    const double t142 = -c3*t138*t7;
    const double t143 = t141 + t142;
    const double t144 = (t140 + t143)*t12 + t10*t137;
    const double t145 = p[0]*t144;
    const double t146 = t11*t5;
    const double t147 = (t5 - c3*t122)*t11;
    const double t148 = t146 - t147;
    const double t149 = p[0]*t148;
    const double t150 = s3*s4;
    const double t151 = t150*t6;
    const double t152 = t11*t151;
    const double t153 = (t150*t7 + t151)*t11;
    const double t154 = t152 - t153;
    const double t155 = p[0]*t154;
    const double t156 = s4*t11;
    const double t157 = t135*t5 + t156*t6;
    const double t158 = 0.5*t23;
    const double t159 = (t130 + t131)*t12 + t127*t158;
    const double t160 = t157*t27 + t159*t22;
    const double t161 = -p[1]*t160;
    const double t162 = (t129 - s3*t1)*t11 + t120*t127;
    const double t163 = (t140 + t142 - t141)*t12 + t136*t158;
    const double t164 = t162*t27 + t163*t22 - s6*t124;
    const double t165 = t125 - p[1]*t164;
    const double t166 = t24*t27 - t35;
    const double t167 = -p[1]*t166;
    const double t168 = t17 - c5*t19*t21 - s5*s6*t24;
    const double t169 = -p[1]*t168;
    const double t170 = t147 - t146;
    const double t171 = t170*t27 - s6*t133;
    const double t172 = t134 - p[1]*t171;
    const double t173 = t153 - t152;
    const double t174 = t121 - t123;
    const double t175 = t173*t27 + t174*t22 - s6*t144;
    const double t176 = t145 - p[1]*t175;
    const double t177 = t15*t22 + t18;
    const double t178 = -p[1]*t177;
    const double t179 = s5*t21;
    const double t180 = c5*t32 - t179 - t52;
    const double t181 = -p[1]*t180;
    const double t182 = t128*t33 + t132;
    const double t183 = t157*t22 + t182*t27 - s6*t148;
    const double t184 = t149 - p[1]*t183;
    const double t185 = (t139 + t143)*t12 + t137*t33;
    const double t186 = t162*t22 + t185*t27 - s6*t154;
    const double t187 = t155 - p[1]*t186;
    const double t188 = t20 - t22*t34;
    const double t189 = -p[1]*t188;
    const double t190 = -c5*s6*t34 - t179*t19 - t58;
    const double t191 = -p[1]*t190;
    const double t192 = t157*t41 + t159*t48;
    const double t193 = c8*t160 - s8*t192;
    const double t194 = t161 - p[2]*t193;
    const double t195 = c6*t124;
    const double t196 = s7*t195 + t162*t41 + t163*t48;
    const double t197 = c8*t164 - s8*t196;
    const double t198 = t165 - p[2]*t197;
    const double t199 = -t46 - t47;
    const double t200 = s4*t199;
    const double t201 = t19*t200;
    const double t202 = t201 + t24*t41;
    const double t203 = c8*t166 - s8*t202;
    const double t204 = t167 - p[2]*t203;
    const double t205 = t17*t19;
    const double t206 = c6*t24;
    const double t207 = s7*t21 + t205*t38 + t206*t45;
    const double t208 = c8*t168 - s8*t207;
    const double t209 = t169 - p[2]*t208;
    const double t210 = p[2]*s8;
    const double t211 = t210*t73;
    const double t212 = -t77 - t78;
    const double t213 = -p[2]*t212;
    const double t214 = c6*t133;
    const double t215 = s7*t214 + t170*t41;
    const double t216 = c8*t171 - s8*t215;
    const double t217 = t172 - p[2]*t216;
    const double t218 = c6*t144;
    const double t219 = s7*t218 + t173*t41 + t174*t48;
    const double t220 = c8*t175 - s8*t219;
    const double t221 = t176 - p[2]*t220;
    const double t222 = t42 - t15*t199;
    const double t223 = c8*t177 - s8*t222;
    const double t224 = t178 - p[2]*t223;
    const double t225 = t17*t45;
    const double t226 = t225 - s7*t28 - t38*t58;
    const double t227 = c8*t180 - s8*t226;
    const double t228 = t181 - p[2]*t227;
    const double t229 = t210*t81;
    const double t230 = -t82 - t83;
    const double t231 = -p[2]*t230;
    const double t232 = c6*t148;
    const double t233 = s7*t232 + t157*t48 + t182*t41;
    const double t234 = c8*t183 - s8*t233;
    const double t235 = t184 - p[2]*t234;
    const double t236 = c6*t154;
    const double t237 = s7*t236 + t162*t48 + t185*t41;
    const double t238 = c8*t186 - s8*t237;
    const double t239 = t187 - p[2]*t238;
    const double t240 = t199*t34 + t43;
    const double t241 = c8*t188 - s8*t240;
    const double t242 = t189 - p[2]*t241;
    const double t243 = c6*t34;
    const double t244 = t19*t225 + t243*t38 - s7*t32;
    const double t245 = c8*t190 - s8*t244;
    const double t246 = t191 - p[2]*t245;
    const double t247 = t210*t85;
    const double t248 = -t86 - t87;
    const double t249 = -p[2]*t248;
    const double t250 = t38 - t71;
    const double t251 = t15*t250;
    const double t252 = s8*t63;
    const double t253 = t40 - t39;
    const double t254 = t15*t253;
    const double t255 = t73*t76;
    const double t256 = t66 - t65;
    const double t257 = c11*s10;
    const double t258 = c10*t64;
    const double t259 = c10*t74;
    const double t260 = c10*s11;
    const double t261 = -s10*t75 - t74;
    const double t262 = t64 - s10*t66;
    const double t263 = t17*t40;
    const double t264 = t76*t81;
    const double t265 = t76*t85;
    const double t266 = c12*t90;
    const double t267 = t100*t266;
    const double t268 = c13*t96;
    const double t269 = (t266 - t268)*t100;
    const double t270 = t269 - t267;
    const double t271 = -p[4]*t270;
    const double t272 = 1.0/t97;
    const double t273 = t104*t272;
    const double t274 = 0.5*t273;
    const double t275 = s12*t92;
    const double t276 = 2.0*c12;
    const double t277 = t275*t276;
    const double t278 = -2.0*s12*t268;
    const double t279 = (t278 - t277)*t101;
    const double t280 = t274*t99 + t279;
    const double t281 = -p[4]*t280;
    const double t282 = s13*t272;
    const double t283 = c12*t282;
    const double t284 = 0.5*t283;
    const double t285 = 2.0*c13*s13;
    const double t286 = t285*t93;
    const double t287 = s13*t96;
    const double t288 = -t276*t287;
    const double t289 = t288 - t285;
    const double t290 = (t286 + t289)*t101 + t284*t99;
    const double t291 = -p[4]*t290;
    const double t292 = t100*t94;
    const double t293 = (t94 - c12*t268)*t100;
    const double t294 = t292 - t293;
    const double t295 = -p[4]*t294;
    const double t296 = s13*t95;
    const double t297 = t100*t296;
    const double t298 = s12*t297;
    const double t299 = (s12*t287 + s12*t296)*t100;
    const double t300 = t298 - t299;
    const double t301 = -p[4]*t300;
    const double t302 = t282*t94 + t297;
    const double t303 = s12*t90;
    const double t304 = (t275 - t303)*t100 + t272*t303*t95;
    const double t305 = s15*t101;
    const double t306 = s14*t110;
    const double t307 = 0.5*t116;
    out[0] = t0;
    out[1] = t14;
    out[2] = t16;
    out[3] = t26;
    out[4] = t31;
    out[5] = t37;
    out[6] = t51;
    out[7] = t57;
    out[8] = t62;
    out[9] = t51 - (t50*t63 + t67*t73 + t76*t79)*p[3];
    out[10] = t57 - (t56*t63 + t67*t81 + t76*t84)*p[3];
    out[11] = t62 - (t61*t63 + t67*t85 + t76*t88)*p[3];
    out[12] = t89;
    out[13] = t103;
    out[14] = t105;
    out[15] = t89 - (t109 + t110 + t111*t113)*p[5];
    out[16] = t103 - (t115 - s15*t102 - t104*t114)*p[5];
    out[17] = t105 - (t116*t117 + t119 - t118)*p[5];
    out[24] = 1.0;
    out[28] = t125;
    out[46] = 1.0;
    out[48] = t134;
    out[49] = t145;
    out[68] = 1.0;
    out[69] = t149;
    out[70] = t155;
    out[87] = 1.0;
    out[90] = t161;
    out[91] = t165;
    out[92] = t167;
    out[93] = t169;
    out[109] = 1.0;
    out[111] = t172;
    out[112] = t176;
    out[113] = t178;
    out[114] = t181;
    out[131] = 1.0;
    out[132] = t184;
    out[133] = t187;
    out[134] = t189;
    out[135] = t191;
    out[150] = 1.0;
    out[153] = t194;
    out[154] = t198;
    out[155] = t204;
    out[156] = t209;
    out[157] = t211;
    out[158] = t213;
    out[172] = 1.0;
    out[174] = t217;
    out[175] = t221;
    out[176] = t224;
    out[177] = t228;
    out[178] = t229;
    out[179] = t231;
    out[194] = 1.0;
    out[195] = t235;
    out[196] = t239;
    out[197] = t242;
    out[198] = t246;
    out[199] = t247;
    out[200] = t249;
    out[213] = 1.0;
    out[216] = t194 - ((c8*t192 + s8*t160)*t76 + (t157*t68 + t159*t72)*t67 + t193*t63)*p[3];
    out[217] = t198 - ((c7*t195 + t162*t68 + t163*t72)*t67 + (c8*t196 + s8*t164)*t76 + t197*t63)*p[3];
    out[218] = t204 - ((c8*t202 + s8*t166)*t76 + (t156*t251 + t24*t68)*t67 + t203*t63)*p[3];
    out[219] = t209 - ((c7*t21 + t205*t47 + t206*t40)*t67 + (c8*t207 + s8*t168)*t76 + t208*t63)*p[3];
    out[220] = t211 - ((t156*t254 + t199*t24 + t44)*t67 + c8*t255 - t252*t73)*p[3];
    out[221] = t213 - (t212*t63 + t50*t76)*p[3];
    out[222] = -(t255 + t256*t79)*p[3];
    out[223] = -(t258*t73 + t259*t79 - t257*t50)*p[3];
    out[224] = -(t261*t73 + t262*t79 - t260*t50)*p[3];
    out[235] = 1.0;
    out[237] = t217 - ((c7*t214 + t170*t68)*t67 + (c8*t215 + s8*t171)*t76 + t216*t63)*p[3];
    out[238] = t221 - ((c7*t218 + t173*t68 + t174*t72)*t67 + (c8*t219 + s8*t175)*t76 + t220*t63)*p[3];
    out[239] = t224 - ((c8*t222 + s8*t177)*t76 + (t69 - t251)*t67 + t223*t63)*p[3];
    out[240] = t228 - ((c8*t226 + s8*t180)*t76 + (t263 - c7*t28 - t47*t58)*t67 + t227*t63)*p[3];
    out[241] = t229 - ((t200 - t254 - t53)*t67 + c8*t264 - t252*t81)*p[3];
    out[242] = t231 - (t230*t63 + t56*t76)*p[3];
    out[243] = -(t256*t84 + t264)*p[3];
    out[244] = -(t258*t81 + t259*t84 - t257*t56)*p[3];
    out[245] = -(t261*t81 + t262*t84 - t260*t56)*p[3];
    out[257] = 1.0;
    out[258] = t235 - ((c7*t232 + t157*t72 + t182*t68)*t67 + (c8*t233 + s8*t183)*t76 + t234*t63)*p[3];
    out[259] = t239 - ((c7*t236 + t162*t72 + t185*t68)*t67 + (c8*t237 + s8*t186)*t76 + t238*t63)*p[3];
    out[260] = t242 - ((c8*t240 + s8*t188)*t76 + (t250*t34 + t70)*t67 + t241*t63)*p[3];
    out[261] = t246 - ((c8*t244 + s8*t190)*t76 + (t19*t263 + t243*t47 - c7*t32)*t67 + t245*t63)*p[3];
    out[262] = t247 - ((t201 + t253*t34 - t59)*t67 + c8*t265 - t252*t85)*p[3];
    out[263] = t249 - (t248*t63 + t61*t76)*p[3];
    out[264] = -(t256*t88 + t265)*p[3];
    out[265] = -(t258*t85 + t259*t88 - t257*t61)*p[3];
    out[266] = -(t261*t85 + t262*t88 - t260*t61)*p[3];
    out[276] = 1.0;
    out[289] = t271;
    out[298] = 1.0;
    out[309] = t281;
    out[310] = t291;
    out[320] = 1.0;
    out[330] = t295;
    out[331] = t301;
    out[339] = 1.0;
    out[351] = -(((t277 + t278)*t101 + t111*t274)*t112 + t114*t302)*p[5];
    out[352] = t271 - (((t289 - t286)*t101 + t111*t284)*t112 + t114*t304 - s15*t270)*p[5];
    out[353] = -(t111*t117 - t119)*p[5];
    out[354] = -(t106 - c14*t108*t110 - s14*t111*t305)*p[5];
    out[361] = 1.0;
    out[372] = t281 - ((t293 - t292)*t114 - s15*t280)*p[5];
    out[373] = t291 - ((t267 - t269)*t112 + (t299 - t298)*t114 - s15*t290)*p[5];
    out[374] = -(t104*t112 + t107)*p[5];
    out[375] = -(c14*t118 - c15*t102 - t306)*p[5];
    out[383] = 1.0;
    out[393] = t295 - ((t273*t307 + t279)*t114 + t112*t302 - s15*t294)*p[5];
    out[394] = t301 - (((t285 + t286 + t288)*t101 + t283*t307)*t114 + t112*t304 - s15*t300)*p[5];
    out[395] = -(t109 - t113*t116)*p[5];
    out[396] = -(-c14*t116*t305 - c15*t104 - t108*t306)*p[5];
    (void)q;
    (void)p;
    (void)out;
}

/* 743 operations */
static void k_markers_jacobian_1(const double *restrict q, const double *restrict p, double *restrict out)
{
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
    const double t0 = c15*s13;
    const double t1 = c14*t0;
    const double t2 = c12*c13;
    const double t3 = 1.0 + t2;
    const double t4 = 1.0/t3;
    const double t5 = c13*s12;
    const double t6 = t4*t5;
    const double t7 = t1*t6;
    const double t8 = s13*s15;
    const double t9 = c15*s14;
    const double t10 = c13*c13;
    const double t11 = s12*s12;
    const double t12 = t10*t11;
    const double t13 = s13*s13;
    const double t14 = t3*t3;
    const double t15 = t14 - t13;
    const double t16 = t12 + t15;
    const double t17 = 0.5*t4;
    const double t18 = t16*t17;
    const double t19 = t18*t9 + t7 + t8;
    const double t20 = c14*s16;
    const double t21 = s15*t20;
    const double t22 = c16*s14;
    const double t23 = t21 - t22;
    const double t24 = s13*t23;
    const double t25 = t24*t6;
    const double t26 = s16*t0;
    const double t27 = s14*s16;
    const double t28 = s15*t27;
    const double t29 = c14*c16;
    const double t30 = t28 + t29;
    const double t31 = t18*t30 + t25 - t26;
    const double t32 = c17*t19 - s17*t31;
    const double t33 = p[4]*s13 + q[0] - p[5]*t19 - p[6]*t32;
    const double t34 = c14*c15;
    const double t35 = -t12;
    const double t36 = t15 + t35;
    const double t37 = t17*t36;
    const double t38 = s15*t37;
    const double t39 = s14*t0;
    const double t40 = t39 - t34*t5 - t38;
    const double t41 = c15*s16;
    const double t42 = t37*t41;
    const double t43 = s13*t30;
    const double t44 = t42 + t43 - t23*t5;
    const double t45 = c17*t40 - s17*t44;
    const double t46 = q[1] - p[4]*t37 - p[5]*t40 - p[6]*t45;
    const double t47 = t13 + t14 + t35;
    const double t48 = t17*t47;
    const double t49 = s15*t5;
    const double t50 = t39*t6;
    const double t51 = t34*t48 + t50 - t49;
    const double t52 = t41*t5;
    const double t53 = t23*t48 + t43*t6 + t52;
    const double t54 = c17*t51 - s17*t53;
    const double t55 = q[2] - p[4]*t5 - p[5]*t51 - p[6]*t54;
    const double t56 = c19*c20;
    const double t57 = c20*s18;
    const double t58 = s19*t57;
    const double t59 = c18*s20;
    const double t60 = t58 - t59;
    const double t61 = s15*t29 + t27;
    const double t62 = s13*t61;
    const double t63 = t6*t62;
    const double t64 = s15*t22;
    const double t65 = t64 - t20;
    const double t66 = t18*t65 + t63 - c16*t0;
    const double t67 = c18*c20;
    const double t68 = s18*s20;
    const double t69 = s19*t67 + t68;
    const double t70 = s17*t19;
    const double t71 = c17*t31;
    const double t72 = t70 + t71;
    const double t73 = c15*c16;
    const double t74 = s13*t65;
    const double t75 = t37*t73 + t74 - t5*t61;
    const double t76 = s17*t40;
    const double t77 = c17*t44;
    const double t78 = t76 + t77;
    const double t79 = t48*t61 + t5*t73 + t6*t74;
    const double t80 = s17*t51;
    const double t81 = c17*t53;
    const double t82 = t80 + t81;
    const double t83 = 1.0/t14;
    const double t84 = s13*t83;
    const double t85 = s13*t4;
    const double t86 = t12*t84 + t2*t85;
    const double t87 = 0.5*t16;
    const double t88 = t5*t83;
    const double t89 = s12*t10;
    const double t90 = 2.0*c12*t89;
    const double t91 = c13*t3;
    const double t92 = -2.0*s12*t91;
    const double t93 = (t90 + t92)*t17 + t87*t88;
    const double t94 = t34*t86 + t9*t93;
    const double t95 = t23*t86 + t30*t93;
    const double t96 = c17*t94 - s17*t95;
    const double t97 = -p[5]*t94 - p[6]*t96;
    const double t98 = s12*t13;
    const double t99 = (t89 - t98)*t4 + t2*t83*t98;
    const double t100 = c15*t99;
    const double t101 = c12*t13;
    const double t102 = t101*t4;
    const double t103 = (t101 - t91)*t4;
    const double t104 = t103 - t102;
    const double t105 = c12*t84;
    const double t106 = 2.0*s13;
    const double t107 = c13*t106;
    const double t108 = t107*t11;
    const double t109 = -t107;
    const double t110 = -c12*t106*t3;
    const double t111 = (t109 + t110 - t108)*t17 + t105*t87;
    const double t112 = c14*t100 + t111*t9 - s15*t104;
    const double t113 = t104*t41 + t111*t30 + t23*t99;
    const double t114 = c17*t112 - s17*t113;
    const double t115 = -p[4]*t104 - p[5]*t112 - p[6]*t114;
    const double t116 = t18*t34 - t50;
    const double t117 = -t28 - t29;
    const double t118 = s13*t117;
    const double t119 = t118*t6;
    const double t120 = t119 + t18*t23;
    const double t121 = c17*t116 - s17*t120;
    const double t122 = -p[5]*t116 - p[6]*t121;
    const double t123 = t0 - c14*t6*t8 - s14*s15*t18;
    const double t124 = t0*t6;
    const double t125 = c15*t18;
    const double t126 = s16*t8 + t124*t20 + t125*t27;
    const double t127 = c17*t123 - s17*t126;
    const double t128 = -p[5]*t123 - p[6]*t127;
    const double t129 = p[6]*s17;
    const double t130 = t129*t66;
    const double t131 = -t70 - t71;
    const double t132 = -p[6]*t131;
    const double t133 = t12*t4;
    const double t134 = (t12 - c12*t91)*t4;
    const double t135 = t134 - t133;
    const double t136 = 0.5*t88;
    const double t137 = (t92 - t90)*t17;
    const double t138 = t136*t36 + t137;
    const double t139 = t135*t34 - s15*t138;
    const double t140 = t135*t23 + t138*t41;
    const double t141 = c17*t139 - s17*t140;
    const double t142 = -p[4]*t138 - p[5]*t139 - p[6]*t141;
    const double t143 = s12*s13;
    const double t144 = t143*t2;
    const double t145 = t144*t4;
    const double t146 = (t143*t3 + t144)*t4;
    const double t147 = t146 - t145;
    const double t148 = 0.5*t105;
    const double t149 = t108 + t110;
    const double t150 = (t109 + t149)*t17 + t148*t36;
    const double t151 = t102 - t103;
    const double t152 = t147*t34 + t151*t9 - s15*t150;
    const double t153 = t147*t23 + t150*t41 + t151*t30;
    const double t154 = c17*t152 - s17*t153;
    const double t155 = -p[4]*t150 - p[5]*t152 - p[6]*t154;
    const double t156 = t1 + t5*t9;
    const double t157 = t24 - t117*t5;
    const double t158 = c17*t156 - s17*t157;
    const double t159 = -p[5]*t156 - p[6]*t158;
    const double t160 = s14*t8;
    const double t161 = c14*t49 - c15*t37 - t160;
    const double t162 = c15*t5;
    const double t163 = t0*t27;
    const double t164 = t163 - s16*t38 - t162*t20;
    const double t165 = c17*t161 - s17*t164;
    const double t166 = -p[5]*t161 - p[6]*t165;
    const double t167 = t129*t75;
    const double t168 = -t76 - t77;
    const double t169 = -p[6]*t168;
    const double t170 = t133 - t134;
    const double t171 = t136*t47 + t137;
    const double t172 = t171*t34 + t86*t9 - s15*t170;
    const double t173 = t170*t41 + t171*t23 + t30*t86;
    const double t174 = c17*t172 - s17*t173;
    const double t175 = -p[4]*t170 - p[5]*t172 - p[6]*t174;
    const double t176 = (t107 + t149)*t17 + t148*t47;
    const double t177 = t145 - t146;
    const double t178 = s14*t100 + t176*t34 - s15*t177;
    const double t179 = t176*t23 + t177*t41 + t30*t99;
    const double t180 = c17*t178 - s17*t179;
    const double t181 = -p[4]*t177 - p[5]*t178 - p[6]*t180;
    const double t182 = t7 - t48*t9;
    const double t183 = t117*t48 + t25;
    const double t184 = c17*t182 - s17*t183;
    const double t185 = -p[5]*t182 - p[6]*t184;
    const double t186 = -c14*s15*t48 - t160*t6 - t162;
    const double t187 = c15*t48;
    const double t188 = t163*t6 + t187*t20 - s16*t49;
    const double t189 = c17*t186 - s17*t188;
    const double t190 = -p[5]*t186 - p[6]*t189;
    const double t191 = t129*t79;
    const double t192 = -t80 - t81;
    const double t193 = -p[6]*t192;
    const double t194 = t20 - t64;
    const double t195 = t194*t5;
    const double t196 = s17*t56;
    const double t197 = t22 - t21;
    const double t198 = t197*t5;
    const double t199 = t66*t69;
    const double t200 = t59 - t58;
    const double t201 = c20*s19;
    const double t202 = c19*t57;
    const double t203 = c19*t67;
    const double t204 = c19*s20;
    const double t205 = -s19*t68 - t67;
    const double t206 = t57 - s19*t59;
    const double t207 = t0*t22;
    const double t208 = t69*t75;
    const double t209 = t69*t79;
    out[18] = t33;
    out[19] = t46;
    out[20] = t55;
    out[21] = t33 - (t32*t56 + t60*t66 + t69*t72)*p[7];
    out[22] = t46 - (t45*t56 + t60*t75 + t69*t78)*p[7];
    out[23] = t55 - (t54*t56 + t60*t79 + t69*t82)*p[7];
    out[402] = 1.0;
    out[414] = t97;
    out[415] = t115;
    out[416] = t122;
    out[417] = t128;
    out[418] = t130;
    out[419] = t132;
    out[424] = 1.0;
    out[435] = t142;
    out[436] = t155;
    out[437] = t159;
    out[438] = t166;
    out[439] = t167;
    out[440] = t169;
    out[446] = 1.0;
    out[456] = t175;
    out[457] = t181;
    out[458] = t185;
    out[459] = t190;
    out[460] = t191;
    out[461] = t193;
    out[465] = 1.0;
    out[477] = t97 - ((c17*t95 + s17*t94)*t69 + (t61*t86 + t65*t93)*t60 + t56*t96)*p[7];
    out[478] = t115 - ((c17*t113 + s17*t112)*t69 + (t104*t73 + t111*t65 + t61*t99)*t60 + t114*t56)*p[7];
    out[479] = t122 - ((c17*t120 + s17*t116)*t69 + (t18*t61 + t195*t85)*t60 + t121*t56)*p[7];
    out[480] = t128 - ((c16*t8 + t124*t29 + t125*t22)*t60 + (c17*t126 + s17*t123)*t69 + t127*t56)*p[7];
    out[481] = t130 - ((t117*t18 + t198*t85 + t26)*t60 + c17*t199 - t196*t66)*p[7];
    out[482] = t132 - (t131*t56 + t32*t69)*p[7];
    out[483] = -(t199 + t200*t72)*p[7];
    out[484] = -(t202*t66 + t203*t72 - t201*t32)*p[7];
    out[485] = -(t205*t66 + t206*t72 - t204*t32)*p[7];
    out[487] = 1.0;
    out[498] = t142 - ((c17*t140 + s17*t139)*t69 + (t135*t61 + t138*t73)*t60 + t141*t56)*p[7];
    out[499] = t155 - ((c17*t153 + s17*t152)*t69 + (t147*t61 + t150*t73 + t151*t65)*t60 + t154*t56)*p[7];
    out[500] = t159 - ((c17*t157 + s17*t156)*t69 + (t62 - t195)*t60 + t158*t56)*p[7];
    out[501] = t166 - ((c17*t164 + s17*t161)*t69 + (t207 - c16*t38 - t162*t29)*t60 + t165*t56)*p[7];
    out[502] = t167 - ((t118 - t198 - t42)*t60 + c17*t208 - t196*t75)*p[7];
    out[503] = t169 - (t168*t56 + t45*t69)*p[7];
    out[504] = -(t200*t78 + t208)*p[7];
    out[505] = -(t202*t75 + t203*t78 - t201*t45)*p[7];
    out[506] = -(t205*t75 + t206*t78 - t204*t45)*p[7];
    out[509] = 1.0;
    out[519] = t175 - ((c17*t173 + s17*t172)*t69 + (t170*t73 + t171*t61 + t65*t86)*t60 + t174*t56)*p[7];
    out[520] = t181 - ((c17*t179 + s17*t178)*t69 + (t176*t61 + t177*t73 + t65*t99)*t60 + t180*t56)*p[7];
    out[521] = t185 - ((c17*t183 + s17*t182)*t69 + (t194*t48 + t63)*t60 + t184*t56)*p[7];
    out[522] = t190 - ((c17*t188 + s17*t186)*t69 + (t187*t29 + t207*t6 - c16*t49)*t60 + t189*t56)*p[7];
    out[523] = t191 - ((t119 + t197*t48 - t52)*t60 + c17*t209 - t196*t79)*p[7];
    out[524] = t193 - (t192*t56 + t54*t69)*p[7];
    out[525] = -(t200*t82 + t209)*p[7];
    out[526] = -(t202*t79 + t203*t82 - t201*t54)*p[7];
    out[527] = -(t205*t79 + t206*t82 - t204*t54)*p[7];
    (void)q;
    (void)p;
    (void)out;
}

/* 204 operations */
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
    const double c15 = cos(q[15]);
    const double s15 = sin(q[15]);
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
    const double t23 = c5*s7;
    const double t24 = c7*s5;
    const double t25 = s6*t23 - t24;
    const double t26 = t10*t25;
    const double t27 = s4*t7;
    const double t28 = s5*s7;
    const double t29 = c5*c7;
    const double t30 = s6*t28 + t29;
    const double t31 = t13*t30 + t26*t27 - s7*t11;
    const double t32 = c8*t14 - s8*t31;
    const double t33 = -t32;
    const double t34 = c6*t9;
    const double t35 = s4*t30;
    const double t36 = s7*t34 + t35 - t26;
    const double t37 = c8*t18 - s8*t36;
    const double t38 = -t37;
    const double t39 = s7*t16 + t12*t35 + t20*t25;
    const double t40 = c8*t21 - s8*t39;
    const double t41 = -t40;
    const double t42 = c10*c11;
    const double t43 = c11*s10;
    const double t44 = s9*t43 - c9*s11;
    const double t45 = s6*t29 + t28;
    const double t46 = t10*t45;
    const double t47 = s6*t24 - t23;
    const double t48 = c9*t43 + s11*s9;
    const double t49 = s4*t47;
    const double t50 = s13*s13;
    const double t51 = -t50;
    const double t52 = c13*c13*s12*s12;
    const double t53 = 1.0 + c12*c13;
    const double t54 = t53*t53;
    const double t55 = t54 - t52;
    const double t56 = 1.0/t53;
    const double t57 = 0.5*t56;
    const double t58 = (t51 + t55)*t57;
    const double t59 = -t58;
    const double t60 = c13*s12;
    const double t61 = -t60;
    const double t62 = c14*c15;
    const double t63 = t60*t62;
    const double t64 = c15*s14;
    const double t65 = s13*t64;
    out[0] = t0;
    out[8] = t9;
    out[16] = t10;
    out[24] = t0;
    out[25] = t15;
    out[32] = t9;
    out[33] = t19;
    out[40] = t10;
    out[41] = t22;
    out[48] = t0;
    out[49] = t15;
    out[50] = t33;
    out[56] = t9;
    out[57] = t19;
    out[58] = t38;
    out[64] = t10;
    out[65] = t22;
    out[66] = t41;
    out[72] = t0;
    out[73] = t15;
    out[74] = t33;
    out[75] = -((c8*t31 + s8*t14)*t48 + (t13*t47 + t27*t46 - c7*t11)*t44 + t32*t42);
    out[80] = t9;
    out[81] = t19;
    out[82] = t38;
    out[83] = -((c7*t34 + t49 - t46)*t44 + (c8*t36 + s8*t18)*t48 + t37*t42);
    out[88] = t10;
    out[89] = t22;
    out[90] = t41;
    out[91] = -((c7*t16 + t12*t49 + t20*t45)*t44 + (c8*t39 + s8*t21)*t48 + t40*t42);
    out[100] = s13;
    out[108] = t59;
    out[116] = t61;
    out[124] = s13;
    out[125] = -((t51 + t52 + t54)*t57*t64 + s13*s15 + s13*t56*t63);
    out[132] = t59;
    out[133] = -(t65 - s15*t58 - t63);
    out[140] = t61;
    out[141] = -((t50 + t55)*t57*t62 + t56*t60*t65 - s15*t60);
    (void)q;
    (void)p;
    (void)out;
}

/* 154 operations */
static void k_params_jacobian_1(const double *restrict q, const double *restrict p, double *restrict out)
{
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
    const double t0 = c15*s13;
    const double t1 = 1.0 + c12*c13;
    const double t2 = 1.0/t1;
    const double t3 = c13*s12;
    const double t4 = t2*t3;
    const double t5 = c13*c13*s12*s12;
    const double t6 = s13*s13;
    const double t7 = -t6;
    const double t8 = t1*t1;
    const double t9 = 0.5*t2;
    const double t10 = (t5 + t7 + t8)*t9;
    const double t11 = c14*t0*t4 + c15*s14*t10 + s13*s15;
    const double t12 = -t11;
    const double t13 = c14*s16;
    const double t14 = c16*s14;
    const double t15 = s15*t13 - t14;
    const double t16 = t15*t3;
    const double t17 = s13*t2;
    const double t18 = s14*s16;
    const double t19 = c14*c16;
    const double t20 = s15*t18 + t19;
    const double t21 = t10*t20 + t16*t17 - s16*t0;
    const double t22 = c17*t11 - s17*t21;
    const double t23 = -t22;
    const double t24 = t8 - t5;
    const double t25 = (t24 + t7)*t9;
    const double t26 = -t25;
    const double t27 = c15*t3;
    const double t28 = s14*t0;
    const double t29 = t28 - c14*t27 - s15*t25;
    const double t30 = -t29;
    const double t31 = c15*t25;
    const double t32 = s13*t20;
    const double t33 = s16*t31 + t32 - t16;
    const double t34 = c17*t29 - s17*t33;
    const double t35 = -t34;
    const double t36 = -t3;
    const double t37 = (t24 + t6)*t9;
    const double t38 = c14*c15*t37 + t28*t4 - s15*t3;
    const double t39 = -t38;
    const double t40 = s16*t27 + t15*t37 + t32*t4;
    const double t41 = c17*t38 - s17*t40;
    const double t42 = -t41;
    const double t43 = c19*c20;
    const double t44 = c20*s19;
    const double t45 = s18*t44 - c18*s20;
    const double t46 = s15*t19 + t18;
    const double t47 = t3*t46;
    const double t48 = s15*t14 - t13;
    const double t49 = c18*t44 + s18*s20;
    const double t50 = s13*t48;
    out[148] = s13;
    out[149] = t12;
    out[150] = t23;
    out[156] = t26;
    out[157] = t30;
    out[158] = t35;
    out[164] = t36;
    out[165] = t39;
    out[166] = t42;
    out[172] = s13;
    out[173] = t12;
    out[174] = t23;
    out[175] = -((c17*t21 + s17*t11)*t49 + (t10*t48 + t17*t47 - c16*t0)*t45 + t22*t43);
    out[180] = t26;
    out[181] = t30;
    out[182] = t35;
    out[183] = -((c16*t31 + t50 - t47)*t45 + (c17*t33 + s17*t29)*t49 + t34*t43);
    out[188] = t36;
    out[189] = t39;
    out[190] = t42;
    out[191] = -((c16*t27 + t37*t46 + t4*t50)*t45 + (c17*t40 + s17*t38)*t49 + t41*t43);
    (void)q;
    (void)p;
    (void)out;
}

/* 334 operations */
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
    const double t25 = c5*s7;
    const double t26 = c7*s5;
    const double t27 = s6*t25 - t26;
    const double t28 = t11*t27;
    const double t29 = s4*t7;
    const double t30 = s5*s7;
    const double t31 = c5*c7;
    const double t32 = s6*t30 + t31;
    const double t33 = t15*t32 + t28*t29 - s7*t13;
    const double t34 = c8*t16 - s8*t33;
    const double t35 = t17 - p[2]*t34;
    const double t36 = c6*t9;
    const double t37 = s4*t32;
    const double t38 = s7*t36 + t37 - t28;
    const double t39 = c8*t20 - s8*t38;
    const double t40 = t21 - p[2]*t39;
    const double t41 = s7*t18 + t14*t37 + t22*t27;
    const double t42 = c8*t23 - s8*t41;
    const double t43 = t24 - p[2]*t42;
    const double t44 = c10*c11;
    const double t45 = c11*s10;
    const double t46 = s9*t45 - c9*s11;
    const double t47 = s6*t31 + t30;
    const double t48 = t11*t47;
    const double t49 = s6*t26 - t25;
    const double t50 = c9*t45 + s11*s9;
    const double t51 = s4*t49;
    const double t52 = p[4]*s13 + q[0];
    const double t53 = s13*s13;
    const double t54 = -t53;
    const double t55 = c13*c13*s12*s12;
    const double t56 = 1.0 + c12*c13;
    const double t57 = t56*t56;
    const double t58 = t57 - t55;
    const double t59 = 1.0/t56;
    const double t60 = 0.5*t59;
    const double t61 = (t54 + t58)*t60;
    const double t62 = q[1] - p[4]*t61;
    const double t63 = c13*s12;
    const double t64 = q[2] - p[4]*t63;
    const double t65 = c15*s13;
    const double t66 = t59*t63;
    const double t67 = (t54 + t55 + t57)*t60;
    const double t68 = c14*t65*t66 + c15*s14*t67 + s13*s15;
    const double t69 = t52 - p[5]*t68;
    const double t70 = c15*t63;
    const double t71 = s14*t65;
    const double t72 = t71 - c14*t70 - s15*t61;
    const double t73 = t62 - p[5]*t72;
    const double t74 = (t53 + t58)*t60;
    const double t75 = c14*c15*t74 + t66*t71 - s15*t63;
    const double t76 = t64 - p[5]*t75;
    const double t77 = c14*s16;
    const double t78 = c16*s14;
    const double t79 = s15*t77 - t78;
    const double t80 = t63*t79;
    const double t81 = s13*t59;
    const double t82 = s14*s16;
    const double t83 = c14*c16;
    const double t84 = s15*t82 + t83;
    const double t85 = t67*t84 + t80*t81 - s16*t65;
    const double t86 = c17*t68 - s17*t85;
    const double t87 = t69 - p[6]*t86;
    const double t88 = c15*t61;
    const double t89 = s13*t84;
    const double t90 = s16*t88 + t89 - t80;
    const double t91 = c17*t72 - s17*t90;
    const double t92 = t73 - p[6]*t91;
    const double t93 = s16*t70 + t66*t89 + t74*t79;
    const double t94 = c17*t75 - s17*t93;
    const double t95 = t76 - p[6]*t94;
    const double t96 = c19*c20;
    const double t97 = c20*s19;
    const double t98 = s18*t97 - c18*s20;
    const double t99 = s15*t83 + t82;
    const double t100 = t63*t99;
    const double t101 = s15*t78 - t77;
    const double t102 = c18*t97 + s18*s20;
    const double t103 = s13*t101;
    out[0] = q[0];
    out[1] = q[1];
    out[2] = q[2];
    out[3] = t0;
    out[4] = t10;
    out[5] = t12;
    out[6] = t17;
    out[7] = t21;
    out[8] = t24;
    out[9] = t35;
    out[10] = t40;
    out[11] = t43;
    out[12] = t35 - ((c8*t33 + s8*t16)*t50 + (t15*t49 + t29*t48 - c7*t13)*t46 + t34*t44)*p[3];
    out[13] = t40 - ((c7*t36 + t51 - t48)*t46 + (c8*t38 + s8*t20)*t50 + t39*t44)*p[3];
    out[14] = t43 - ((c7*t18 + t14*t51 + t22*t47)*t46 + (c8*t41 + s8*t23)*t50 + t42*t44)*p[3];
    out[15] = t52;
    out[16] = t62;
    out[17] = t64;
    out[18] = t69;
    out[19] = t73;
    out[20] = t76;
    out[21] = t87;
    out[22] = t92;
    out[23] = t95;
    out[24] = t87 - ((c17*t85 + s17*t68)*t102 + (t100*t81 + t101*t67 - c16*t65)*t98 + t86*t96)*p[7];
    out[25] = t92 - ((c16*t88 + t103 - t100)*t98 + (c17*t90 + s17*t72)*t102 + t91*t96)*p[7];
    out[26] = t95 - ((c16*t70 + t103*t66 + t74*t99)*t98 + (c17*t93 + s17*t75)*t102 + t94*t96)*p[7];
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
/* 16 operations */
static void chain_m0(const double *restrict D, const double *restrict J, double *restrict H)
{
    memset(H, 0, 2 * NS * sizeof(double));
    H[0] = D[0];
    H[1] = D[1];
    H[2] = D[2];
    H[3] = D[1]*J[24] + D[2]*J[45];
    H[4] = D[0]*J[4] + D[1]*J[25] + D[2]*J[46];
    H[21] = D[3];
    H[22] = D[4];
    H[23] = D[5];
    H[24] = D[4]*J[24] + D[5]*J[45];
    H[25] = D[3]*J[4] + D[4]*J[25] + D[5]*J[46];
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
    H[3] = D[0]*J[3] + D[1]*J[24] + D[2]*J[45];
    H[4] = D[0]*J[4] + D[1]*J[25] + D[2]*J[46];
    H[5] = D[0]*J[5] + D[1]*J[26] + D[2]*J[47];
    H[6] = D[0]*J[6] + D[1]*J[27] + D[2]*J[48];
    H[21] = D[3];
    H[22] = D[4];
    H[23] = D[5];
    H[24] = D[3]*J[3] + D[4]*J[24] + D[5]*J[45];
    H[25] = D[3]*J[4] + D[4]*J[25] + D[5]*J[46];
    H[26] = D[3]*J[5] + D[4]*J[26] + D[5]*J[47];
    H[27] = D[3]*J[6] + D[4]*J[27] + D[5]*J[48];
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
    H[3] = D[0]*J[3] + D[1]*J[24] + D[2]*J[45];
    H[4] = D[0]*J[4] + D[1]*J[25] + D[2]*J[46];
    H[5] = D[0]*J[5] + D[1]*J[26] + D[2]*J[47];
    H[6] = D[0]*J[6] + D[1]*J[27] + D[2]*J[48];
    H[7] = D[0]*J[7] + D[1]*J[28] + D[2]*J[49];
    H[8] = D[0]*J[8] + D[1]*J[29] + D[2]*J[50];
    H[21] = D[3];
    H[22] = D[4];
    H[23] = D[5];
    H[24] = D[3]*J[3] + D[4]*J[24] + D[5]*J[45];
    H[25] = D[3]*J[4] + D[4]*J[25] + D[5]*J[46];
    H[26] = D[3]*J[5] + D[4]*J[26] + D[5]*J[47];
    H[27] = D[3]*J[6] + D[4]*J[27] + D[5]*J[48];
    H[28] = D[3]*J[7] + D[4]*J[28] + D[5]*J[49];
    H[29] = D[3]*J[8] + D[4]*J[29] + D[5]*J[50];
    (void)D;
    (void)J;
}

/* 90 operations */
static void chain_m3(const double *restrict D, const double *restrict J, double *restrict H)
{
    memset(H, 0, 2 * NS * sizeof(double));
    H[0] = D[0];
    H[1] = D[1];
    H[2] = D[2];
    H[3] = D[0]*J[3] + D[1]*J[24] + D[2]*J[45];
    H[4] = D[0]*J[4] + D[1]*J[25] + D[2]*J[46];
    H[5] = D[0]*J[5] + D[1]*J[26] + D[2]*J[47];
    H[6] = D[0]*J[6] + D[1]*J[27] + D[2]*J[48];
    H[7] = D[0]*J[7] + D[1]*J[28] + D[2]*J[49];
    H[8] = D[0]*J[8] + D[1]*J[29] + D[2]*J[50];
    H[9] = D[0]*J[9] + D[1]*J[30] + D[2]*J[51];
    H[10] = D[0]*J[10] + D[1]*J[31] + D[2]*J[52];
    H[11] = D[0]*J[11] + D[1]*J[32] + D[2]*J[53];
    H[21] = D[3];
    H[22] = D[4];
    H[23] = D[5];
    H[24] = D[3]*J[3] + D[4]*J[24] + D[5]*J[45];
    H[25] = D[3]*J[4] + D[4]*J[25] + D[5]*J[46];
    H[26] = D[3]*J[5] + D[4]*J[26] + D[5]*J[47];
    H[27] = D[3]*J[6] + D[4]*J[27] + D[5]*J[48];
    H[28] = D[3]*J[7] + D[4]*J[28] + D[5]*J[49];
    H[29] = D[3]*J[8] + D[4]*J[29] + D[5]*J[50];
    H[30] = D[3]*J[9] + D[4]*J[30] + D[5]*J[51];
    H[31] = D[3]*J[10] + D[4]*J[31] + D[5]*J[52];
    H[32] = D[3]*J[11] + D[4]*J[32] + D[5]*J[53];
    (void)D;
    (void)J;
}

/* 16 operations */
static void chain_m4(const double *restrict D, const double *restrict J, double *restrict H)
{
    memset(H, 0, 2 * NS * sizeof(double));
    H[0] = D[0];
    H[1] = D[1];
    H[2] = D[2];
    H[12] = D[1]*J[33] + D[2]*J[54];
    H[13] = D[0]*J[13] + D[1]*J[34] + D[2]*J[55];
    H[21] = D[3];
    H[22] = D[4];
    H[23] = D[5];
    H[33] = D[4]*J[33] + D[5]*J[54];
    H[34] = D[3]*J[13] + D[4]*J[34] + D[5]*J[55];
    (void)D;
    (void)J;
}

/* 40 operations */
static void chain_m5(const double *restrict D, const double *restrict J, double *restrict H)
{
    memset(H, 0, 2 * NS * sizeof(double));
    H[0] = D[0];
    H[1] = D[1];
    H[2] = D[2];
    H[12] = D[0]*J[12] + D[1]*J[33] + D[2]*J[54];
    H[13] = D[0]*J[13] + D[1]*J[34] + D[2]*J[55];
    H[14] = D[0]*J[14] + D[1]*J[35] + D[2]*J[56];
    H[15] = D[0]*J[15] + D[1]*J[36] + D[2]*J[57];
    H[21] = D[3];
    H[22] = D[4];
    H[23] = D[5];
    H[33] = D[3]*J[12] + D[4]*J[33] + D[5]*J[54];
    H[34] = D[3]*J[13] + D[4]*J[34] + D[5]*J[55];
    H[35] = D[3]*J[14] + D[4]*J[35] + D[5]*J[56];
    H[36] = D[3]*J[15] + D[4]*J[36] + D[5]*J[57];
    (void)D;
    (void)J;
}

/* 60 operations */
static void chain_m6(const double *restrict D, const double *restrict J, double *restrict H)
{
    memset(H, 0, 2 * NS * sizeof(double));
    H[0] = D[0];
    H[1] = D[1];
    H[2] = D[2];
    H[12] = D[0]*J[12] + D[1]*J[33] + D[2]*J[54];
    H[13] = D[0]*J[13] + D[1]*J[34] + D[2]*J[55];
    H[14] = D[0]*J[14] + D[1]*J[35] + D[2]*J[56];
    H[15] = D[0]*J[15] + D[1]*J[36] + D[2]*J[57];
    H[16] = D[0]*J[16] + D[1]*J[37] + D[2]*J[58];
    H[17] = D[0]*J[17] + D[1]*J[38] + D[2]*J[59];
    H[21] = D[3];
    H[22] = D[4];
    H[23] = D[5];
    H[33] = D[3]*J[12] + D[4]*J[33] + D[5]*J[54];
    H[34] = D[3]*J[13] + D[4]*J[34] + D[5]*J[55];
    H[35] = D[3]*J[14] + D[4]*J[35] + D[5]*J[56];
    H[36] = D[3]*J[15] + D[4]*J[36] + D[5]*J[57];
    H[37] = D[3]*J[16] + D[4]*J[37] + D[5]*J[58];
    H[38] = D[3]*J[17] + D[4]*J[38] + D[5]*J[59];
    (void)D;
    (void)J;
}

/* 90 operations */
static void chain_m7(const double *restrict D, const double *restrict J, double *restrict H)
{
    memset(H, 0, 2 * NS * sizeof(double));
    H[0] = D[0];
    H[1] = D[1];
    H[2] = D[2];
    H[12] = D[0]*J[12] + D[1]*J[33] + D[2]*J[54];
    H[13] = D[0]*J[13] + D[1]*J[34] + D[2]*J[55];
    H[14] = D[0]*J[14] + D[1]*J[35] + D[2]*J[56];
    H[15] = D[0]*J[15] + D[1]*J[36] + D[2]*J[57];
    H[16] = D[0]*J[16] + D[1]*J[37] + D[2]*J[58];
    H[17] = D[0]*J[17] + D[1]*J[38] + D[2]*J[59];
    H[18] = D[0]*J[18] + D[1]*J[39] + D[2]*J[60];
    H[19] = D[0]*J[19] + D[1]*J[40] + D[2]*J[61];
    H[20] = D[0]*J[20] + D[1]*J[41] + D[2]*J[62];
    H[21] = D[3];
    H[22] = D[4];
    H[23] = D[5];
    H[33] = D[3]*J[12] + D[4]*J[33] + D[5]*J[54];
    H[34] = D[3]*J[13] + D[4]*J[34] + D[5]*J[55];
    H[35] = D[3]*J[14] + D[4]*J[35] + D[5]*J[56];
    H[36] = D[3]*J[15] + D[4]*J[36] + D[5]*J[57];
    H[37] = D[3]*J[16] + D[4]*J[37] + D[5]*J[58];
    H[38] = D[3]*J[17] + D[4]*J[38] + D[5]*J[59];
    H[39] = D[3]*J[18] + D[4]*J[39] + D[5]*J[60];
    H[40] = D[3]*J[19] + D[4]*J[40] + D[5]*J[61];
    H[41] = D[3]*J[20] + D[4]*J[41] + D[5]*J[62];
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

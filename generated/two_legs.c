/* Generated measurement model two_legs -- generated, do not edit.
 * Source: two_legs (sha256 2a9d1108e446075e74e7d316531ea4d44d9a8baf38aa1df4b52bf888d00817e2)
 * Generator: gamodel codegen 0.2.0
 * Regenerate with: gamodel generate two_legs
 * Operation counts (C kernels, after cse): markers 356, markers_jacobian 1667, params_jacobian 321, joints 324
 * Measurement (gam_measure_all, 1 / 2 / 3 cameras): 3167 / 4667 / 6167 operations
 * (markers_jacobian + 134 per projection with its Jacobian + the chain rule per marker).
 *
 * Layouts (row-major, per state): markers (N_MARKER, 3); markers_jacobian: positions (N_MARKER, 3)
 * then d/dq (N_MARKER, 3, N_STATE); params_jacobian (N_MARKER, 3, N_PARAM); joints (N_SEGMENT + 1, 3).
 * Cameras: packed rows fx, fy, cx, cy, k1, k2, p1, p2, k3, R (9, row-major), t (3).
 */
#include <math.h>
#include <string.h>

#define NS 18
#define NP 8
#define NM 8
#define NJ 27
#define N_MJ 456
#define N_PJ 192

static const char model_name[] = "two_legs";

/* 193 operations */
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
    const double t13 = 0.5*t7;
    const double t14 = c3*t13;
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
    const double t33 = (t0 + t5)*t13;
    const double t34 = s5*t21;
    const double t35 = t23*t33 + t26*t34 - s7*t19;
    const double t36 = t20 - p[1]*t35;
    const double t37 = s7*s8;
    const double t38 = c6*t37 - c8*s6;
    const double t39 = c7*s8;
    const double t40 = c6*c8 + s6*t37;
    const double t41 = t11*t39 + t22*t38 + t25*t40;
    const double t42 = c9*t27 + s9*t41;
    const double t43 = t28 - p[2]*t42;
    const double t44 = t17*t39 + t29*t38 + t30*t40;
    const double t45 = c9*t31 + s9*t44;
    const double t46 = t32 - p[2]*t45;
    const double t47 = t19*t39 + t33*t38 + t34*t40;
    const double t48 = c9*t35 + s9*t47;
    const double t49 = t36 - p[2]*t48;
    const double t50 = c9*t41 - s9*t27;
    const double t51 = 0.8799890002062457*p[3];
    const double t52 = 0.47499406261132576*p[3];
    const double t53 = c9*t44 - s9*t31;
    const double t54 = c9*t47 - s9*t35;
    const double t55 = 1.0 + c11*c12;
    const double t56 = (t55*t55 - c12*c12*s11*s11 - s12*s12)/t55;
    out[0] = t12;
    out[1] = t18;
    out[2] = t20;
    out[3] = t28;
    out[4] = t32;
    out[5] = t36;
    out[6] = t43;
    out[7] = t46;
    out[8] = t49;
    out[9] = (c10*t50 - s10*t42)*t51 + t43 - (c10*t42 + s10*t50)*t52;
    out[10] = (c10*t53 - s10*t45)*t51 + t46 - (c10*t45 + s10*t53)*t52;
    out[11] = (c10*t54 - s10*t48)*t51 + t49 - (c10*t48 + s10*t54)*t52;
    out[12] = q[0] - (-c3*s12 - t56*t8)*p[4];
    out[13] = q[1] - (0.5*c3*t56 - s12*s3)*p[4];
    out[14] = q[2] - c12*p[4]*s11;
    (void)q;
    (void)p;
    (void)out;
}

/* 163 operations */
static void k_markers_1(const double *restrict q, const double *restrict p, double *restrict out)
{
    const double c3 = cos(q[3]);
    const double s3 = sin(q[3]);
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
    const double t0 = c12*s11;
    const double t1 = c3*s12;
    const double t2 = 1.0 + c11*c12;
    const double t3 = 1.0/t2;
    const double t4 = t0*t3;
    const double t5 = s3*t0 + t1*t4;
    const double t6 = c13*c14;
    const double t7 = s12*s12;
    const double t8 = -t7;
    const double t9 = c12*c12*s11*s11;
    const double t10 = t2*t2;
    const double t11 = t10 - t9;
    const double t12 = t11 + t8;
    const double t13 = 0.5*t3;
    const double t14 = s3*t13;
    const double t15 = -t1 - t12*t14;
    const double t16 = s12*s3;
    const double t17 = -t16;
    const double t18 = t10 + t8 + t9;
    const double t19 = c3*t13;
    const double t20 = t17 + t18*t19;
    const double t21 = c14*s13;
    const double t22 = t20*t21 + t5*t6 - s14*t15;
    const double t23 = q[0] - p[4]*t15 - p[5]*t22;
    const double t24 = t16*t4 - c3*t0;
    const double t25 = t12*t19 + t17;
    const double t26 = t1 + t14*t18;
    const double t27 = t21*t26 + t24*t6 - s14*t25;
    const double t28 = q[1] - p[4]*t25 - p[5]*t27;
    const double t29 = (t11 + t7)*t13;
    const double t30 = s12*t4;
    const double t31 = t21*t30 + t29*t6 - s14*t0;
    const double t32 = q[2] - p[4]*t0 - p[5]*t31;
    const double t33 = s14*s15;
    const double t34 = c13*t33 - c15*s13;
    const double t35 = c14*s15;
    const double t36 = c13*c15 + s13*t33;
    const double t37 = t15*t35 + t20*t36 + t34*t5;
    const double t38 = c16*t22 + s16*t37;
    const double t39 = t23 - p[6]*t38;
    const double t40 = t24*t34 + t25*t35 + t26*t36;
    const double t41 = c16*t27 + s16*t40;
    const double t42 = t28 - p[6]*t41;
    const double t43 = t0*t35 + t29*t34 + t30*t36;
    const double t44 = c16*t31 + s16*t43;
    const double t45 = t32 - p[6]*t44;
    const double t46 = c16*t37 - s16*t22;
    const double t47 = 0.8799890002062457*p[7];
    const double t48 = 0.47499406261132576*p[7];
    const double t49 = c16*t40 - s16*t27;
    const double t50 = c16*t43 - s16*t31;
    out[15] = t23;
    out[16] = t28;
    out[17] = t32;
    out[18] = t39;
    out[19] = t42;
    out[20] = t45;
    out[21] = (c17*t46 - s17*t38)*t47 + t39 - (c17*t38 + s17*t46)*t48;
    out[22] = (c17*t49 - s17*t41)*t47 + t42 - (c17*t41 + s17*t49)*t48;
    out[23] = (c17*t50 - s17*t44)*t47 + t45 - (c17*t44 + s17*t50)*t48;
    (void)q;
    (void)p;
    (void)out;
}

/* 878 operations */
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
    const double t42 = s6*t41;
    const double t43 = c7*t42 + t28*t38 - t39;
    const double t44 = t23 - p[1]*t43;
    const double t45 = s7*t24;
    const double t46 = t0 + t8;
    const double t47 = t11*t46;
    const double t48 = s5*t10;
    const double t49 = t24*t48;
    const double t50 = t28*t47 + t32*t49 - t45;
    const double t51 = t25 - p[1]*t50;
    const double t52 = c9*t33;
    const double t53 = c6*s8;
    const double t54 = c8*s6;
    const double t55 = s7*t53 - t54;
    const double t56 = c7*t15;
    const double t57 = s6*s8;
    const double t58 = s7*t57;
    const double t59 = c6*c8;
    const double t60 = t58 + t59;
    const double t61 = s8*t56 + t27*t55 + t31*t60;
    const double t62 = s9*t61;
    const double t63 = t52 + t62;
    const double t64 = -p[2]*t63;
    const double t65 = t35 + t64;
    const double t66 = c9*t43;
    const double t67 = c7*t22;
    const double t68 = s8*t67 + t38*t55 + t41*t60;
    const double t69 = s9*t68;
    const double t70 = t66 + t69;
    const double t71 = t44 - p[2]*t70;
    const double t72 = c9*t50;
    const double t73 = c7*s8;
    const double t74 = t24*t73 + t47*t55 + t49*t60;
    const double t75 = s9*t74;
    const double t76 = t72 + t75;
    const double t77 = t51 - p[2]*t76;
    const double t78 = c9*t61 - s9*t33;
    const double t79 = c10*t78;
    const double t80 = t79 - s10*t63;
    const double t81 = 0.8799890002062457*p[3];
    const double t82 = c10*t63;
    const double t83 = s10*t78;
    const double t84 = 0.47499406261132576*p[3];
    const double t85 = t80*t81 - (t82 + t83)*t84;
    const double t86 = c9*t68 - s9*t43;
    const double t87 = c10*t86;
    const double t88 = t87 - s10*t70;
    const double t89 = c10*t70;
    const double t90 = s10*t86;
    const double t91 = c10*t76;
    const double t92 = c9*t74 - s9*t50;
    const double t93 = s10*t92;
    const double t94 = c10*t92;
    const double t95 = t94 - s10*t76;
    const double t96 = c12*c12;
    const double t97 = s11*s11;
    const double t98 = t96*t97;
    const double t99 = s12*s12;
    const double t100 = c11*c12;
    const double t101 = 1.0 + t100;
    const double t102 = t101*t101;
    const double t103 = t102 - t98 - t99;
    const double t104 = 1.0/t101;
    const double t105 = 0.5*t104;
    const double t106 = t103*t105;
    const double t107 = -(-c3*s12 - s3*t106)*p[4];
    const double t108 = c3*t106;
    const double t109 = s12*s3;
    const double t110 = c12*s11;
    const double t111 = t20 - t19;
    const double t112 = p[0]*t111;
    const double t113 = 0.5*t9;
    const double t114 = 1.0/t7;
    const double t115 = t114*t24;
    const double t116 = s4*t3;
    const double t117 = 2.0*c4*t116;
    const double t118 = c5*t6;
    const double t119 = -2.0*s4*t118;
    const double t120 = (t119 - t117)*t11;
    const double t121 = t113*t115 + t120;
    const double t122 = p[0]*t121;
    const double t123 = -s3*t122;
    const double t124 = s5*t114;
    const double t125 = c4*t124;
    const double t126 = 2.0*s5;
    const double t127 = c5*t126;
    const double t128 = t127*t2;
    const double t129 = -c4*t126*t6;
    const double t130 = t129 - t127;
    const double t131 = (t128 + t130)*t11 + t113*t125;
    const double t132 = c4*t0;
    const double t133 = t10*t132;
    const double t134 = (t132 - t118)*t10;
    const double t135 = t134 - t133;
    const double t136 = c3*t135 - s3*t131;
    const double t137 = p[0]*t136;
    const double t138 = c3*t122;
    const double t139 = c3*t131 + s3*t135;
    const double t140 = p[0]*t139;
    const double t141 = t10*t4;
    const double t142 = (t4 - c4*t118)*t10;
    const double t143 = t141 - t142;
    const double t144 = p[0]*t143;
    const double t145 = s4*s5;
    const double t146 = t145*t5;
    const double t147 = t10*t146;
    const double t148 = (t145*t6 + t146)*t10;
    const double t149 = t147 - t148;
    const double t150 = p[0]*t149;
    const double t151 = t36 - t37;
    const double t152 = t14 - t40;
    const double t153 = t151*t28 + t152*t32 - s7*t111;
    const double t154 = t112 - p[1]*t153;
    const double t155 = s7*t121;
    const double t156 = t142 - t141;
    const double t157 = t124*t4 + t48*t5;
    const double t158 = c3*t157 - s3*t156;
    const double t159 = 0.5*t115;
    const double t160 = (t117 + t119)*t11 + t159*t30;
    const double t161 = t160*t32;
    const double t162 = c3*t161 + s3*t155 + t158*t28;
    const double t163 = t123 - p[1]*t162;
    const double t164 = t148 - t147;
    const double t165 = s4*t0;
    const double t166 = (t116 - t165)*t10 + t114*t165*t5;
    const double t167 = c3*t166 - s3*t164;
    const double t168 = t133 - t134;
    const double t169 = 0.5*t125;
    const double t170 = (t130 - t128)*t11 + t169*t30;
    const double t171 = c3*t170 - s3*t168;
    const double t172 = t167*t28 + t171*t32 - s7*t136;
    const double t173 = t137 - p[1]*t172;
    const double t174 = t28*t31 - t27*t32;
    const double t175 = -p[1]*t174;
    const double t176 = c6*s7;
    const double t177 = -s6*s7*t31 - t176*t27 - t56;
    const double t178 = -p[1]*t177;
    const double t179 = t16 + t34;
    const double t180 = c3*t156 + s3*t157;
    const double t181 = s3*t161 + t180*t28 - c3*t155;
    const double t182 = t138 - p[1]*t181;
    const double t183 = c3*t164 + s3*t166;
    const double t184 = c3*t168 + s3*t170;
    const double t185 = t183*t28 + t184*t32 - s7*t139;
    const double t186 = t140 - p[1]*t185;
    const double t187 = t28*t41 - t32*t38;
    const double t188 = -p[1]*t187;
    const double t189 = -s7*t42 - t176*t38 - t67;
    const double t190 = -p[1]*t189;
    const double t191 = t120 + t159*t46;
    const double t192 = t157*t32 + t191*t28 - s7*t143;
    const double t193 = t144 - p[1]*t192;
    const double t194 = (t127 + t128 + t129)*t11 + t169*t46;
    const double t195 = t166*t32 + t194*t28 - s7*t149;
    const double t196 = t150 - p[1]*t195;
    const double t197 = t28*t49 - t32*t47;
    const double t198 = -p[1]*t197;
    const double t199 = c7*t24;
    const double t200 = -s6*t45*t48 - t176*t47 - t199;
    const double t201 = -p[1]*t200;
    const double t202 = t111*t73 + t151*t55 + t152*t60;
    const double t203 = c9*t153 + s9*t202;
    const double t204 = t154 - p[2]*t203;
    const double t205 = t121*t73;
    const double t206 = t160*t60;
    const double t207 = c3*t206 + t158*t55 - s3*t205;
    const double t208 = c9*t162 + s9*t207;
    const double t209 = t163 - p[2]*t208;
    const double t210 = t136*t73 + t167*t55 + t171*t60;
    const double t211 = c9*t172 + s9*t210;
    const double t212 = t173 - p[2]*t211;
    const double t213 = -t58 - t59;
    const double t214 = t213*t27 + t31*t55;
    const double t215 = c9*t174 + s9*t214;
    const double t216 = t175 - p[2]*t215;
    const double t217 = c7*t53;
    const double t218 = c7*t57;
    const double t219 = t217*t27 + t218*t31 - s8*t29;
    const double t220 = c9*t177 + s9*t219;
    const double t221 = t178 - p[2]*t220;
    const double t222 = s7*t59 + t57;
    const double t223 = s7*t54 - t53;
    const double t224 = c8*t56 + t222*t27 + t223*t31;
    const double t225 = s9*t224;
    const double t226 = -p[2]*t225;
    const double t227 = -p[2]*t78;
    const double t228 = t179 + t64;
    const double t229 = c3*t205 + s3*t206 + t180*t55;
    const double t230 = c9*t181 + s9*t229;
    const double t231 = t182 - p[2]*t230;
    const double t232 = t139*t73 + t183*t55 + t184*t60;
    const double t233 = c9*t185 + s9*t232;
    const double t234 = t186 - p[2]*t233;
    const double t235 = t213*t38 + t41*t55;
    const double t236 = c9*t187 + s9*t235;
    const double t237 = t188 - p[2]*t236;
    const double t238 = t217*t38 + t218*t41 - s8*t39;
    const double t239 = c9*t189 + s9*t238;
    const double t240 = t190 - p[2]*t239;
    const double t241 = c8*t67 + t222*t38 + t223*t41;
    const double t242 = s9*t241;
    const double t243 = -p[2]*t242;
    const double t244 = -p[2]*t86;
    const double t245 = t143*t73 + t157*t60 + t191*t55;
    const double t246 = c9*t192 + s9*t245;
    const double t247 = t193 - p[2]*t246;
    const double t248 = t149*t73 + t166*t60 + t194*t55;
    const double t249 = c9*t195 + s9*t248;
    const double t250 = t196 - p[2]*t249;
    const double t251 = t213*t47 + t49*t55;
    const double t252 = c9*t197 + s9*t251;
    const double t253 = t198 - p[2]*t252;
    const double t254 = t199*t48*t57 + t217*t47 - s8*t45;
    const double t255 = c9*t200 + s9*t254;
    const double t256 = t201 - p[2]*t255;
    const double t257 = c8*t199 + t222*t47 + t223*t49;
    const double t258 = s9*t257;
    const double t259 = -p[2]*t258;
    const double t260 = -p[2]*t92;
    const double t261 = c9*t202 - s9*t153;
    const double t262 = c9*t207 - s9*t162;
    const double t263 = c9*t210 - s9*t172;
    const double t264 = c9*t214 - s9*t174;
    const double t265 = c9*t219 - s9*t177;
    const double t266 = c9*t224;
    const double t267 = -t52 - t62;
    const double t268 = -t83;
    const double t269 = c9*t229 - s9*t181;
    const double t270 = c9*t232 - s9*t185;
    const double t271 = c9*t235 - s9*t187;
    const double t272 = c9*t238 - s9*t189;
    const double t273 = c9*t241;
    const double t274 = -t66 - t69;
    const double t275 = -t90;
    const double t276 = c9*t245 - s9*t192;
    const double t277 = c9*t248 - s9*t195;
    const double t278 = c9*t251 - s9*t197;
    const double t279 = c9*t254 - s9*t200;
    const double t280 = c9*t257;
    const double t281 = -t72 - t75;
    const double t282 = -t93;
    const double t283 = 0.5*t103/t102;
    const double t284 = 2.0*c11;
    const double t285 = c12*t101;
    const double t286 = ((-2.0*s11*t285 - s11*t284*t96)*t105 + t110*t283)*p[4];
    const double t287 = 2.0*c12*s12;
    const double t288 = s12*t101;
    const double t289 = (t287*t97 - t284*t288 - t287)*t105 + c11*s12*t283;
    const double t290 = c11*t99;
    const double t291 = (t290 - t285)*t104 - t104*t290;
    const double t292 = s11*s12*t100;
    out[0] = t17;
    out[1] = t23;
    out[2] = t25;
    out[3] = t35;
    out[4] = t44;
    out[5] = t51;
    out[6] = t65;
    out[7] = t71;
    out[8] = t77;
    out[9] = t65 + t85;
    out[10] = t71 + t81*t88 - (t89 + t90)*t84;
    out[11] = t77 + t81*t95 - (t91 + t93)*t84;
    out[12] = q[0] + t107;
    out[13] = q[1] - (t108 - t109)*p[4];
    out[14] = q[2] - p[4]*t110;
    out[24] = 1.0;
    out[27] = t112;
    out[28] = t123;
    out[29] = t137;
    out[43] = 1.0;
    out[45] = t16;
    out[46] = t138;
    out[47] = t140;
    out[62] = 1.0;
    out[64] = t144;
    out[65] = t150;
    out[78] = 1.0;
    out[81] = t154;
    out[82] = t163;
    out[83] = t173;
    out[84] = t175;
    out[85] = t178;
    out[97] = 1.0;
    out[99] = t179;
    out[100] = t182;
    out[101] = t186;
    out[102] = t188;
    out[103] = t190;
    out[116] = 1.0;
    out[118] = t193;
    out[119] = t196;
    out[120] = t198;
    out[121] = t201;
    out[132] = 1.0;
    out[135] = t204;
    out[136] = t209;
    out[137] = t212;
    out[138] = t216;
    out[139] = t221;
    out[140] = t226;
    out[141] = t227;
    out[151] = 1.0;
    out[153] = t228;
    out[154] = t231;
    out[155] = t234;
    out[156] = t237;
    out[157] = t240;
    out[158] = t243;
    out[159] = t244;
    out[170] = 1.0;
    out[172] = t247;
    out[173] = t250;
    out[174] = t253;
    out[175] = t256;
    out[176] = t259;
    out[177] = t260;
    out[186] = 1.0;
    out[189] = (c10*t261 - s10*t203)*t81 + t204 - (c10*t203 + s10*t261)*t84;
    out[190] = (c10*t262 - s10*t208)*t81 + t209 - (c10*t208 + s10*t262)*t84;
    out[191] = (c10*t263 - s10*t211)*t81 + t212 - (c10*t211 + s10*t263)*t84;
    out[192] = (c10*t264 - s10*t215)*t81 + t216 - (c10*t215 + s10*t264)*t84;
    out[193] = (c10*t265 - s10*t220)*t81 + t221 - (c10*t220 + s10*t265)*t84;
    out[194] = (c10*t266 - s10*t225)*t81 + t226 - (c10*t225 + s10*t266)*t84;
    out[195] = (c10*t267 + t268)*t81 + t227 - (s10*t267 + t79)*t84;
    out[196] = (t268 - t82)*t81 - t80*t84;
    out[205] = 1.0;
    out[207] = t228 + t85;
    out[208] = (c10*t269 - s10*t230)*t81 + t231 - (c10*t230 + s10*t269)*t84;
    out[209] = (c10*t270 - s10*t233)*t81 + t234 - (c10*t233 + s10*t270)*t84;
    out[210] = (c10*t271 - s10*t236)*t81 + t237 - (c10*t236 + s10*t271)*t84;
    out[211] = (c10*t272 - s10*t239)*t81 + t240 - (c10*t239 + s10*t272)*t84;
    out[212] = (c10*t273 - s10*t242)*t81 + t243 - (c10*t242 + s10*t273)*t84;
    out[213] = (c10*t274 + t275)*t81 + t244 - (s10*t274 + t87)*t84;
    out[214] = (t275 - t89)*t81 - t84*t88;
    out[224] = 1.0;
    out[226] = (c10*t276 - s10*t246)*t81 + t247 - (c10*t246 + s10*t276)*t84;
    out[227] = (c10*t277 - s10*t249)*t81 + t250 - (c10*t249 + s10*t277)*t84;
    out[228] = (c10*t278 - s10*t252)*t81 + t253 - (c10*t252 + s10*t278)*t84;
    out[229] = (c10*t279 - s10*t255)*t81 + t256 - (c10*t255 + s10*t279)*t84;
    out[230] = (c10*t280 - s10*t258)*t81 + t259 - (c10*t258 + s10*t280)*t84;
    out[231] = (c10*t281 + t282)*t81 + t260 - (s10*t281 + t94)*t84;
    out[232] = (t282 - t91)*t81 - t84*t95;
    out[240] = 1.0;
    out[243] = -(t109 - t108)*p[4];
    out[251] = s3*t286;
    out[252] = -(c3*t291 - s3*t289)*p[4];
    out[259] = 1.0;
    out[261] = t107;
    out[269] = -c3*t286;
    out[270] = -(c3*t289 + s3*t291)*p[4];
    out[278] = 1.0;
    out[287] = -(t104*t98 - (t98 - c11*t285)*t104)*p[4];
    out[288] = -(t104*t292 - (s11*t288 + t292)*t104)*p[4];
    (void)q;
    (void)p;
    (void)out;
}

/* 789 operations */
static void k_markers_jacobian_1(const double *restrict q, const double *restrict p, double *restrict out)
{
    const double c3 = cos(q[3]);
    const double s3 = sin(q[3]);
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
    const double t0 = c12*s11;
    const double t1 = c3*s12;
    const double t2 = c11*c12;
    const double t3 = 1.0 + t2;
    const double t4 = 1.0/t3;
    const double t5 = t0*t4;
    const double t6 = s3*t0 + t1*t5;
    const double t7 = c13*t6;
    const double t8 = s12*s12;
    const double t9 = -t8;
    const double t10 = c12*c12;
    const double t11 = s11*s11;
    const double t12 = t10*t11;
    const double t13 = t3*t3;
    const double t14 = t13 - t12;
    const double t15 = t14 + t9;
    const double t16 = 0.5*t4;
    const double t17 = s3*t16;
    const double t18 = -t1;
    const double t19 = t18 - t15*t17;
    const double t20 = s14*t19;
    const double t21 = s12*s3;
    const double t22 = -t21;
    const double t23 = t12 + t13 + t9;
    const double t24 = c3*t16;
    const double t25 = t22 + t23*t24;
    const double t26 = c14*s13;
    const double t27 = c14*t7 + t25*t26 - t20;
    const double t28 = -p[4]*t19 - p[5]*t27;
    const double t29 = q[0] + t28;
    const double t30 = c3*t0;
    const double t31 = t21*t5;
    const double t32 = t31 - t30;
    const double t33 = c13*c14;
    const double t34 = t15*t24;
    const double t35 = t22 + t34;
    const double t36 = s14*t35;
    const double t37 = t17*t23;
    const double t38 = t1 + t37;
    const double t39 = t26*t38 + t32*t33 - t36;
    const double t40 = q[1] - p[4]*t35 - p[5]*t39;
    const double t41 = t14 + t8;
    const double t42 = t16*t41;
    const double t43 = s14*t0;
    const double t44 = s12*t5;
    const double t45 = t26*t44 + t33*t42 - t43;
    const double t46 = q[2] - p[4]*t0 - p[5]*t45;
    const double t47 = c16*t27;
    const double t48 = c13*s15;
    const double t49 = c15*s13;
    const double t50 = s14*t48 - t49;
    const double t51 = c14*t19;
    const double t52 = s13*s15;
    const double t53 = s14*t52;
    const double t54 = c13*c15;
    const double t55 = t53 + t54;
    const double t56 = s15*t51 + t25*t55 + t50*t6;
    const double t57 = s16*t56;
    const double t58 = t47 + t57;
    const double t59 = -p[6]*t58;
    const double t60 = t29 + t59;
    const double t61 = c16*t39;
    const double t62 = c14*t35;
    const double t63 = s15*t62 + t32*t50 + t38*t55;
    const double t64 = s16*t63;
    const double t65 = t61 + t64;
    const double t66 = t40 - p[6]*t65;
    const double t67 = c16*t45;
    const double t68 = c14*s15;
    const double t69 = t0*t68 + t42*t50 + t44*t55;
    const double t70 = s16*t69;
    const double t71 = t67 + t70;
    const double t72 = t46 - p[6]*t71;
    const double t73 = c16*t56 - s16*t27;
    const double t74 = c17*t73;
    const double t75 = t74 - s17*t58;
    const double t76 = 0.8799890002062457*p[7];
    const double t77 = c17*t58;
    const double t78 = s17*t73;
    const double t79 = 0.47499406261132576*p[7];
    const double t80 = t75*t76 - (t77 + t78)*t79;
    const double t81 = c16*t63 - s16*t39;
    const double t82 = c17*t81;
    const double t83 = t82 - s17*t65;
    const double t84 = c17*t65;
    const double t85 = s17*t81;
    const double t86 = c16*t69 - s16*t45;
    const double t87 = c17*t86;
    const double t88 = t87 - s17*t71;
    const double t89 = c17*t71;
    const double t90 = s17*t86;
    const double t91 = t30 - t31;
    const double t92 = t21 - t34;
    const double t93 = t18 - t37;
    const double t94 = t26*t93 + t33*t91 - s14*t92;
    const double t95 = -p[4]*t92 - p[5]*t94;
    const double t96 = t12*t4;
    const double t97 = c12*t3;
    const double t98 = (t12 - c11*t97)*t4;
    const double t99 = t98 - t96;
    const double t100 = 1.0/t13;
    const double t101 = s12*t100;
    const double t102 = s12*t2;
    const double t103 = t102*t4;
    const double t104 = t101*t12 + t103;
    const double t105 = c3*t104 - s3*t99;
    const double t106 = t0*t100;
    const double t107 = 0.5*t15;
    const double t108 = s11*t10;
    const double t109 = 2.0*c11;
    const double t110 = t108*t109;
    const double t111 = -2.0*s11*t97;
    const double t112 = (t111 - t110)*t16;
    const double t113 = t106*t107 + t112;
    const double t114 = s14*t113;
    const double t115 = 0.5*t23;
    const double t116 = (t110 + t111)*t16 + t106*t115;
    const double t117 = t116*t26;
    const double t118 = c3*t117 + s3*t114 + t105*t33;
    const double t119 = p[4]*t113;
    const double t120 = s3*t119 - p[5]*t118;
    const double t121 = s11*t103;
    const double t122 = s12*t3;
    const double t123 = (s11*t102 + s11*t122)*t4;
    const double t124 = t123 - t121;
    const double t125 = c11*t8;
    const double t126 = (t108 - s11*t8)*t4 + t106*t125;
    const double t127 = c3*t126 - s3*t124;
    const double t128 = c11*t101;
    const double t129 = 2.0*c12*s12;
    const double t130 = -t129;
    const double t131 = t11*t129;
    const double t132 = -t109*t122;
    const double t133 = t131 + t132;
    const double t134 = (t130 + t133)*t16 + t107*t128;
    const double t135 = t125*t4;
    const double t136 = (t125 - t97)*t4;
    const double t137 = t136 - t135;
    const double t138 = c3*t137 - s3*t134;
    const double t139 = t135 - t136;
    const double t140 = (t130 + t132 - t131)*t16 + t115*t128;
    const double t141 = c3*t140 - s3*t139;
    const double t142 = t127*t33 + t141*t26 - s14*t138;
    const double t143 = -p[4]*t138 - p[5]*t142;
    const double t144 = t25*t33 - t26*t6;
    const double t145 = -p[5]*t144;
    const double t146 = s13*s14;
    const double t147 = -s14*t7 - t146*t25 - t51;
    const double t148 = -p[5]*t147;
    const double t149 = c3*t99 + s3*t104;
    const double t150 = s3*t117 + t149*t33 - c3*t114;
    const double t151 = -c3*t119 - p[5]*t150;
    const double t152 = c3*t134 + s3*t137;
    const double t153 = c3*t124 + s3*t126;
    const double t154 = c3*t139 + s3*t140;
    const double t155 = t153*t33 + t154*t26 - s14*t152;
    const double t156 = -p[4]*t152 - p[5]*t155;
    const double t157 = t33*t38 - t26*t32;
    const double t158 = -p[5]*t157;
    const double t159 = c13*s14;
    const double t160 = -t146*t38 - t159*t32 - t62;
    const double t161 = -p[5]*t160;
    const double t162 = 0.5*t41;
    const double t163 = t106*t162 + t112;
    const double t164 = t96 - t98;
    const double t165 = t104*t26 + t163*t33 - s14*t164;
    const double t166 = -p[4]*t164 - p[5]*t165;
    const double t167 = (t129 + t133)*t16 + t128*t162;
    const double t168 = t121 - t123;
    const double t169 = t126*t26 + t167*t33 - s14*t168;
    const double t170 = -p[4]*t168 - p[5]*t169;
    const double t171 = t33*t44 - t26*t42;
    const double t172 = -p[5]*t171;
    const double t173 = c14*t0;
    const double t174 = -t146*t44 - t159*t42 - t173;
    const double t175 = -p[5]*t174;
    const double t176 = t50*t91 + t55*t93 + t68*t92;
    const double t177 = c16*t94 + s16*t176;
    const double t178 = t95 - p[6]*t177;
    const double t179 = t113*t68;
    const double t180 = t116*t55;
    const double t181 = c3*t180 + t105*t50 - s3*t179;
    const double t182 = c16*t118 + s16*t181;
    const double t183 = t120 - p[6]*t182;
    const double t184 = t127*t50 + t138*t68 + t141*t55;
    const double t185 = c16*t142 + s16*t184;
    const double t186 = t143 - p[6]*t185;
    const double t187 = -t53 - t54;
    const double t188 = t187*t6 + t25*t50;
    const double t189 = c16*t144 + s16*t188;
    const double t190 = t145 - p[6]*t189;
    const double t191 = c14*t48;
    const double t192 = c14*t52;
    const double t193 = t191*t6 + t192*t25 - s15*t20;
    const double t194 = c16*t147 + s16*t193;
    const double t195 = t148 - p[6]*t194;
    const double t196 = s14*t54 + t52;
    const double t197 = s14*t49 - t48;
    const double t198 = c15*t51 + t196*t6 + t197*t25;
    const double t199 = s16*t198;
    const double t200 = -p[6]*t199;
    const double t201 = -p[6]*t73;
    const double t202 = t28 + t59;
    const double t203 = c3*t179 + s3*t180 + t149*t50;
    const double t204 = c16*t150 + s16*t203;
    const double t205 = t151 - p[6]*t204;
    const double t206 = t152*t68 + t153*t50 + t154*t55;
    const double t207 = c16*t155 + s16*t206;
    const double t208 = t156 - p[6]*t207;
    const double t209 = t187*t32 + t38*t50;
    const double t210 = c16*t157 + s16*t209;
    const double t211 = t158 - p[6]*t210;
    const double t212 = t191*t32 + t192*t38 - s15*t36;
    const double t213 = c16*t160 + s16*t212;
    const double t214 = t161 - p[6]*t213;
    const double t215 = c15*t62 + t196*t32 + t197*t38;
    const double t216 = p[6]*s16;
    const double t217 = -t215*t216;
    const double t218 = -p[6]*t81;
    const double t219 = t104*t55 + t163*t50 + t164*t68;
    const double t220 = c16*t165 + s16*t219;
    const double t221 = t166 - p[6]*t220;
    const double t222 = t126*t55 + t167*t50 + t168*t68;
    const double t223 = c16*t169 + s16*t222;
    const double t224 = t170 - p[6]*t223;
    const double t225 = t187*t42 + t44*t50;
    const double t226 = c16*t171 + s16*t225;
    const double t227 = t172 - p[6]*t226;
    const double t228 = s12*t173*t4*t52 + t191*t42 - s15*t43;
    const double t229 = c16*t174 + s16*t228;
    const double t230 = t175 - p[6]*t229;
    const double t231 = c15*t173 + t196*t42 + t197*t44;
    const double t232 = -t216*t231;
    const double t233 = -p[6]*t86;
    const double t234 = c16*t176 - s16*t94;
    const double t235 = c16*t181 - s16*t118;
    const double t236 = c16*t184 - s16*t142;
    const double t237 = c16*t188 - s16*t144;
    const double t238 = c16*t193 - s16*t147;
    const double t239 = c16*t198;
    const double t240 = -t47 - t57;
    const double t241 = -t78;
    const double t242 = c16*t203 - s16*t150;
    const double t243 = c16*t206 - s16*t155;
    const double t244 = c16*t209 - s16*t157;
    const double t245 = c16*t212 - s16*t160;
    const double t246 = c17*t215;
    const double t247 = s17*t215;
    const double t248 = -t61 - t64;
    const double t249 = -t85;
    const double t250 = c16*t219 - s16*t165;
    const double t251 = c16*t222 - s16*t169;
    const double t252 = c16*t225 - s16*t171;
    const double t253 = c16*t228 - s16*t174;
    const double t254 = c17*t231;
    const double t255 = s17*t231;
    const double t256 = -t67 - t70;
    const double t257 = -t90;
    out[15] = t29;
    out[16] = t40;
    out[17] = t46;
    out[18] = t60;
    out[19] = t66;
    out[20] = t72;
    out[21] = t60 + t80;
    out[22] = t66 + t76*t83 - (t84 + t85)*t79;
    out[23] = t72 + t76*t88 - (t89 + t90)*t79;
    out[294] = 1.0;
    out[297] = t95;
    out[305] = t120;
    out[306] = t143;
    out[307] = t145;
    out[308] = t148;
    out[313] = 1.0;
    out[315] = t28;
    out[323] = t151;
    out[324] = t156;
    out[325] = t158;
    out[326] = t161;
    out[332] = 1.0;
    out[341] = t166;
    out[342] = t170;
    out[343] = t172;
    out[344] = t175;
    out[348] = 1.0;
    out[351] = t178;
    out[359] = t183;
    out[360] = t186;
    out[361] = t190;
    out[362] = t195;
    out[363] = t200;
    out[364] = t201;
    out[367] = 1.0;
    out[369] = t202;
    out[377] = t205;
    out[378] = t208;
    out[379] = t211;
    out[380] = t214;
    out[381] = t217;
    out[382] = t218;
    out[386] = 1.0;
    out[395] = t221;
    out[396] = t224;
    out[397] = t227;
    out[398] = t230;
    out[399] = t232;
    out[400] = t233;
    out[402] = 1.0;
    out[405] = (c17*t234 - s17*t177)*t76 + t178 - (c17*t177 + s17*t234)*t79;
    out[413] = (c17*t235 - s17*t182)*t76 + t183 - (c17*t182 + s17*t235)*t79;
    out[414] = (c17*t236 - s17*t185)*t76 + t186 - (c17*t185 + s17*t236)*t79;
    out[415] = (c17*t237 - s17*t189)*t76 + t190 - (c17*t189 + s17*t237)*t79;
    out[416] = (c17*t238 - s17*t194)*t76 + t195 - (c17*t194 + s17*t238)*t79;
    out[417] = (c17*t239 - s17*t199)*t76 + t200 - (c17*t199 + s17*t239)*t79;
    out[418] = (c17*t240 + t241)*t76 + t201 - (s17*t240 + t74)*t79;
    out[419] = (t241 - t77)*t76 - t75*t79;
    out[421] = 1.0;
    out[423] = t202 + t80;
    out[431] = (c17*t242 - s17*t204)*t76 + t205 - (c17*t204 + s17*t242)*t79;
    out[432] = (c17*t243 - s17*t207)*t76 + t208 - (c17*t207 + s17*t243)*t79;
    out[433] = (c17*t244 - s17*t210)*t76 + t211 - (c17*t210 + s17*t244)*t79;
    out[434] = (c17*t245 - s17*t213)*t76 + t214 - (c17*t213 + s17*t245)*t79;
    out[435] = (c16*t246 - s16*t247)*t76 + t217 - (c16*t247 + s16*t246)*t79;
    out[436] = (c17*t248 + t249)*t76 + t218 - (s17*t248 + t82)*t79;
    out[437] = (t249 - t84)*t76 - t79*t83;
    out[440] = 1.0;
    out[449] = (c17*t250 - s17*t220)*t76 + t221 - (c17*t220 + s17*t250)*t79;
    out[450] = (c17*t251 - s17*t223)*t76 + t224 - (c17*t223 + s17*t251)*t79;
    out[451] = (c17*t252 - s17*t226)*t76 + t227 - (c17*t226 + s17*t252)*t79;
    out[452] = (c17*t253 - s17*t229)*t76 + t230 - (c17*t229 + s17*t253)*t79;
    out[453] = (c16*t254 - s16*t255)*t76 + t232 - (c16*t255 + s16*t254)*t79;
    out[454] = (c17*t256 + t257)*t76 + t233 - (s17*t256 + t87)*t79;
    out[455] = (t257 - t89)*t76 - t79*t88;
    (void)q;
    (void)p;
    (void)out;
}

/* 172 operations */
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
    const double t0 = c5*c5*s4*s4;
    const double t1 = -t0;
    const double t2 = s5*s5;
    const double t3 = 1.0 + c4*c5;
    const double t4 = t3*t3;
    const double t5 = t4 - t2;
    const double t6 = 1.0/t3;
    const double t7 = 0.5*t6;
    const double t8 = (t1 + t5)*t7;
    const double t9 = c3*s5;
    const double t10 = -s3*t8 - t9;
    const double t11 = s3*s5;
    const double t12 = -t11;
    const double t13 = c3*t8 + t12;
    const double t14 = c5*s4;
    const double t15 = t14*t6;
    const double t16 = s3*t14 + t15*t9;
    const double t17 = c6*c7;
    const double t18 = (t0 + t5)*t7;
    const double t19 = c3*t18 + t12;
    const double t20 = c7*s6;
    const double t21 = t16*t17 + t19*t20 - s7*t10;
    const double t22 = -t21;
    const double t23 = t11*t15 - c3*t14;
    const double t24 = s3*t18 + t9;
    const double t25 = t17*t23 + t20*t24 - s7*t13;
    const double t26 = -t25;
    const double t27 = (t1 + t2 + t4)*t7;
    const double t28 = s5*t15;
    const double t29 = t17*t27 + t20*t28 - s7*t14;
    const double t30 = -t29;
    const double t31 = s7*s8;
    const double t32 = c6*t31 - c8*s6;
    const double t33 = c7*s8;
    const double t34 = c6*c8 + s6*t31;
    const double t35 = t10*t33 + t16*t32 + t19*t34;
    const double t36 = c9*t21 + s9*t35;
    const double t37 = -t36;
    const double t38 = t13*t33 + t23*t32 + t24*t34;
    const double t39 = c9*t25 + s9*t38;
    const double t40 = -t39;
    const double t41 = t14*t33 + t27*t32 + t28*t34;
    const double t42 = c9*t29 + s9*t41;
    const double t43 = -t42;
    const double t44 = c9*t35 - s9*t21;
    const double t45 = c9*t38 - s9*t25;
    const double t46 = c9*t41 - s9*t29;
    const double t47 = 1.0 + c11*c12;
    const double t48 = 0.5*(t47*t47 - c12*c12*s11*s11 - s12*s12)/t47;
    out[0] = t10;
    out[8] = t13;
    out[16] = t14;
    out[24] = t10;
    out[25] = t22;
    out[32] = t13;
    out[33] = t26;
    out[40] = t14;
    out[41] = t30;
    out[48] = t10;
    out[49] = t22;
    out[50] = t37;
    out[56] = t13;
    out[57] = t26;
    out[58] = t40;
    out[64] = t14;
    out[65] = t30;
    out[66] = t43;
    out[72] = t10;
    out[73] = t22;
    out[74] = t37;
    out[75] = 0.8799890002062457*(c10*t44 - s10*t36) - 0.47499406261132576*(c10*t36 + s10*t44);
    out[80] = t13;
    out[81] = t26;
    out[82] = t40;
    out[83] = 0.8799890002062457*(c10*t45 - s10*t39) - 0.47499406261132576*(c10*t39 + s10*t45);
    out[88] = t14;
    out[89] = t30;
    out[90] = t43;
    out[91] = 0.8799890002062457*(c10*t46 - s10*t42) - 0.47499406261132576*(c10*t42 + s10*t46);
    out[100] = -(-c3*s12 - s3*t48);
    out[108] = -(c3*t48 - s12*s3);
    out[116] = -c12*s11;
    (void)q;
    (void)p;
    (void)out;
}

/* 149 operations */
static void k_params_jacobian_1(const double *restrict q, const double *restrict p, double *restrict out)
{
    const double c3 = cos(q[3]);
    const double s3 = sin(q[3]);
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
    const double t0 = s12*s12;
    const double t1 = -t0;
    const double t2 = c12*c12*s11*s11;
    const double t3 = 1.0 + c11*c12;
    const double t4 = t3*t3;
    const double t5 = t4 - t2;
    const double t6 = t1 + t5;
    const double t7 = 1.0/t3;
    const double t8 = 0.5*t7;
    const double t9 = s3*t8;
    const double t10 = c3*s12;
    const double t11 = -t10 - t6*t9;
    const double t12 = -t11;
    const double t13 = c12*s11;
    const double t14 = t13*t7;
    const double t15 = s3*t13 + t10*t14;
    const double t16 = c13*c14;
    const double t17 = s12*s3;
    const double t18 = -t17;
    const double t19 = t1 + t2 + t4;
    const double t20 = c3*t8;
    const double t21 = t18 + t19*t20;
    const double t22 = c14*s13;
    const double t23 = t15*t16 + t21*t22 - s14*t11;
    const double t24 = -t23;
    const double t25 = t18 + t20*t6;
    const double t26 = -t25;
    const double t27 = t14*t17 - c3*t13;
    const double t28 = t10 + t19*t9;
    const double t29 = t16*t27 + t22*t28 - s14*t25;
    const double t30 = -t29;
    const double t31 = -t13;
    const double t32 = (t0 + t5)*t8;
    const double t33 = s12*t14;
    const double t34 = t16*t32 + t22*t33 - s14*t13;
    const double t35 = -t34;
    const double t36 = s14*s15;
    const double t37 = c13*t36 - c15*s13;
    const double t38 = c14*s15;
    const double t39 = c13*c15 + s13*t36;
    const double t40 = t11*t38 + t15*t37 + t21*t39;
    const double t41 = c16*t23 + s16*t40;
    const double t42 = -t41;
    const double t43 = t25*t38 + t27*t37 + t28*t39;
    const double t44 = c16*t29 + s16*t43;
    const double t45 = -t44;
    const double t46 = t13*t38 + t32*t37 + t33*t39;
    const double t47 = c16*t34 + s16*t46;
    const double t48 = -t47;
    const double t49 = c16*t40 - s16*t23;
    const double t50 = c16*t43 - s16*t29;
    const double t51 = c16*t46 - s16*t34;
    out[124] = t12;
    out[125] = t24;
    out[132] = t26;
    out[133] = t30;
    out[140] = t31;
    out[141] = t35;
    out[148] = t12;
    out[149] = t24;
    out[150] = t42;
    out[156] = t26;
    out[157] = t30;
    out[158] = t45;
    out[164] = t31;
    out[165] = t35;
    out[166] = t48;
    out[172] = t12;
    out[173] = t24;
    out[174] = t42;
    out[175] = 0.8799890002062457*(c17*t49 - s17*t41) - 0.47499406261132576*(c17*t41 + s17*t49);
    out[180] = t26;
    out[181] = t30;
    out[182] = t45;
    out[183] = 0.8799890002062457*(c17*t50 - s17*t44) - 0.47499406261132576*(c17*t44 + s17*t50);
    out[188] = t31;
    out[189] = t35;
    out[190] = t48;
    out[191] = 0.8799890002062457*(c17*t51 - s17*t47) - 0.47499406261132576*(c17*t47 + s17*t51);
    (void)q;
    (void)p;
    (void)out;
}

/* 324 operations */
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
    const double t0 = s5*s5;
    const double t1 = -t0;
    const double t2 = c5*c5*s4*s4;
    const double t3 = 1.0 + c4*c5;
    const double t4 = t3*t3;
    const double t5 = t4 - t2;
    const double t6 = 1.0/t3;
    const double t7 = 0.5*t6;
    const double t8 = (t1 + t5)*t7;
    const double t9 = c3*s5;
    const double t10 = -s3*t8 - t9;
    const double t11 = p[0]*t10 + q[0];
    const double t12 = s3*s5;
    const double t13 = -t12;
    const double t14 = c3*t8 + t13;
    const double t15 = p[0]*t14 + q[1];
    const double t16 = c5*s4;
    const double t17 = p[0]*t16 + q[2];
    const double t18 = t16*t6;
    const double t19 = s3*t16 + t18*t9;
    const double t20 = c6*c7;
    const double t21 = (t1 + t2 + t4)*t7;
    const double t22 = c3*t21 + t13;
    const double t23 = c7*s6;
    const double t24 = t19*t20 + t22*t23 - s7*t10;
    const double t25 = t11 - p[1]*t24;
    const double t26 = t12*t18 - c3*t16;
    const double t27 = s3*t21 + t9;
    const double t28 = t20*t26 + t23*t27 - s7*t14;
    const double t29 = t15 - p[1]*t28;
    const double t30 = (t0 + t5)*t7;
    const double t31 = s5*t18;
    const double t32 = t20*t30 + t23*t31 - s7*t16;
    const double t33 = t17 - p[1]*t32;
    const double t34 = s7*s8;
    const double t35 = c6*t34 - c8*s6;
    const double t36 = c7*s8;
    const double t37 = c6*c8 + s6*t34;
    const double t38 = t10*t36 + t19*t35 + t22*t37;
    const double t39 = c9*t24 + s9*t38;
    const double t40 = t25 - p[2]*t39;
    const double t41 = t14*t36 + t26*t35 + t27*t37;
    const double t42 = c9*t28 + s9*t41;
    const double t43 = t29 - p[2]*t42;
    const double t44 = t16*t36 + t30*t35 + t31*t37;
    const double t45 = c9*t32 + s9*t44;
    const double t46 = t33 - p[2]*t45;
    const double t47 = c9*t38 - s9*t24;
    const double t48 = 0.8799890002062457*p[3];
    const double t49 = 0.47499406261132576*p[3];
    const double t50 = c9*t41 - s9*t28;
    const double t51 = c9*t44 - s9*t32;
    const double t52 = s12*s12;
    const double t53 = -t52;
    const double t54 = c12*c12*s11*s11;
    const double t55 = 1.0 + c11*c12;
    const double t56 = t55*t55;
    const double t57 = t56 - t54;
    const double t58 = t53 + t57;
    const double t59 = 1.0/t55;
    const double t60 = 0.5*t59;
    const double t61 = s3*t60;
    const double t62 = c3*s12;
    const double t63 = -t58*t61 - t62;
    const double t64 = q[0] - p[4]*t63;
    const double t65 = c3*t60;
    const double t66 = s12*s3;
    const double t67 = -t66;
    const double t68 = t58*t65 + t67;
    const double t69 = q[1] - p[4]*t68;
    const double t70 = c12*s11;
    const double t71 = q[2] - p[4]*t70;
    const double t72 = t59*t70;
    const double t73 = s3*t70 + t62*t72;
    const double t74 = c13*c14;
    const double t75 = t53 + t54 + t56;
    const double t76 = t65*t75 + t67;
    const double t77 = c14*s13;
    const double t78 = t73*t74 + t76*t77 - s14*t63;
    const double t79 = t64 - p[5]*t78;
    const double t80 = t66*t72 - c3*t70;
    const double t81 = t61*t75 + t62;
    const double t82 = t74*t80 + t77*t81 - s14*t68;
    const double t83 = t69 - p[5]*t82;
    const double t84 = (t52 + t57)*t60;
    const double t85 = s12*t72;
    const double t86 = t74*t84 + t77*t85 - s14*t70;
    const double t87 = t71 - p[5]*t86;
    const double t88 = s14*s15;
    const double t89 = c13*t88 - c15*s13;
    const double t90 = c14*s15;
    const double t91 = c13*c15 + s13*t88;
    const double t92 = t63*t90 + t73*t89 + t76*t91;
    const double t93 = c16*t78 + s16*t92;
    const double t94 = t79 - p[6]*t93;
    const double t95 = t68*t90 + t80*t89 + t81*t91;
    const double t96 = c16*t82 + s16*t95;
    const double t97 = t83 - p[6]*t96;
    const double t98 = t70*t90 + t84*t89 + t85*t91;
    const double t99 = c16*t86 + s16*t98;
    const double t100 = t87 - p[6]*t99;
    const double t101 = c16*t92 - s16*t78;
    const double t102 = 0.8799890002062457*p[7];
    const double t103 = 0.47499406261132576*p[7];
    const double t104 = c16*t95 - s16*t82;
    const double t105 = c16*t98 - s16*t86;
    out[0] = q[0];
    out[1] = q[1];
    out[2] = q[2];
    out[3] = t11;
    out[4] = t15;
    out[5] = t17;
    out[6] = t25;
    out[7] = t29;
    out[8] = t33;
    out[9] = t40;
    out[10] = t43;
    out[11] = t46;
    out[12] = (c10*t47 - s10*t39)*t48 + t40 - (c10*t39 + s10*t47)*t49;
    out[13] = (c10*t50 - s10*t42)*t48 + t43 - (c10*t42 + s10*t50)*t49;
    out[14] = (c10*t51 - s10*t45)*t48 + t46 - (c10*t45 + s10*t51)*t49;
    out[15] = t64;
    out[16] = t69;
    out[17] = t71;
    out[18] = t79;
    out[19] = t83;
    out[20] = t87;
    out[21] = t94;
    out[22] = t97;
    out[23] = t100;
    out[24] = (c17*t101 - s17*t93)*t102 + t94 - (c17*t93 + s17*t101)*t103;
    out[25] = (c17*t104 - s17*t96)*t102 + t97 - (c17*t96 + s17*t104)*t103;
    out[26] = (c17*t105 - s17*t99)*t102 + t100 - (c17*t99 + s17*t105)*t103;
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
    H[3] = D[0]*J[3] + D[1]*J[21];
    H[4] = D[0]*J[4] + D[1]*J[22] + D[2]*J[40];
    H[5] = D[0]*J[5] + D[1]*J[23] + D[2]*J[41];
    H[18] = D[3];
    H[19] = D[4];
    H[20] = D[5];
    H[21] = D[3]*J[3] + D[4]*J[21];
    H[22] = D[3]*J[4] + D[4]*J[22] + D[5]*J[40];
    H[23] = D[3]*J[5] + D[4]*J[23] + D[5]*J[41];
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
    H[3] = D[0]*J[3] + D[1]*J[21];
    H[4] = D[0]*J[4] + D[1]*J[22] + D[2]*J[40];
    H[5] = D[0]*J[5] + D[1]*J[23] + D[2]*J[41];
    H[6] = D[0]*J[6] + D[1]*J[24] + D[2]*J[42];
    H[7] = D[0]*J[7] + D[1]*J[25] + D[2]*J[43];
    H[18] = D[3];
    H[19] = D[4];
    H[20] = D[5];
    H[21] = D[3]*J[3] + D[4]*J[21];
    H[22] = D[3]*J[4] + D[4]*J[22] + D[5]*J[40];
    H[23] = D[3]*J[5] + D[4]*J[23] + D[5]*J[41];
    H[24] = D[3]*J[6] + D[4]*J[24] + D[5]*J[42];
    H[25] = D[3]*J[7] + D[4]*J[25] + D[5]*J[43];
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
    H[3] = D[0]*J[3] + D[1]*J[21];
    H[4] = D[0]*J[4] + D[1]*J[22] + D[2]*J[40];
    H[5] = D[0]*J[5] + D[1]*J[23] + D[2]*J[41];
    H[6] = D[0]*J[6] + D[1]*J[24] + D[2]*J[42];
    H[7] = D[0]*J[7] + D[1]*J[25] + D[2]*J[43];
    H[8] = D[0]*J[8] + D[1]*J[26] + D[2]*J[44];
    H[9] = D[0]*J[9] + D[1]*J[27] + D[2]*J[45];
    H[18] = D[3];
    H[19] = D[4];
    H[20] = D[5];
    H[21] = D[3]*J[3] + D[4]*J[21];
    H[22] = D[3]*J[4] + D[4]*J[22] + D[5]*J[40];
    H[23] = D[3]*J[5] + D[4]*J[23] + D[5]*J[41];
    H[24] = D[3]*J[6] + D[4]*J[24] + D[5]*J[42];
    H[25] = D[3]*J[7] + D[4]*J[25] + D[5]*J[43];
    H[26] = D[3]*J[8] + D[4]*J[26] + D[5]*J[44];
    H[27] = D[3]*J[9] + D[4]*J[27] + D[5]*J[45];
    (void)D;
    (void)J;
}

/* 76 operations */
static void chain_m3(const double *restrict D, const double *restrict J, double *restrict H)
{
    memset(H, 0, 2 * NS * sizeof(double));
    H[0] = D[0];
    H[1] = D[1];
    H[2] = D[2];
    H[3] = D[0]*J[3] + D[1]*J[21];
    H[4] = D[0]*J[4] + D[1]*J[22] + D[2]*J[40];
    H[5] = D[0]*J[5] + D[1]*J[23] + D[2]*J[41];
    H[6] = D[0]*J[6] + D[1]*J[24] + D[2]*J[42];
    H[7] = D[0]*J[7] + D[1]*J[25] + D[2]*J[43];
    H[8] = D[0]*J[8] + D[1]*J[26] + D[2]*J[44];
    H[9] = D[0]*J[9] + D[1]*J[27] + D[2]*J[45];
    H[10] = D[0]*J[10] + D[1]*J[28] + D[2]*J[46];
    H[18] = D[3];
    H[19] = D[4];
    H[20] = D[5];
    H[21] = D[3]*J[3] + D[4]*J[21];
    H[22] = D[3]*J[4] + D[4]*J[22] + D[5]*J[40];
    H[23] = D[3]*J[5] + D[4]*J[23] + D[5]*J[41];
    H[24] = D[3]*J[6] + D[4]*J[24] + D[5]*J[42];
    H[25] = D[3]*J[7] + D[4]*J[25] + D[5]*J[43];
    H[26] = D[3]*J[8] + D[4]*J[26] + D[5]*J[44];
    H[27] = D[3]*J[9] + D[4]*J[27] + D[5]*J[45];
    H[28] = D[3]*J[10] + D[4]*J[28] + D[5]*J[46];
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
    H[3] = D[0]*J[3] + D[1]*J[21];
    H[11] = D[0]*J[11] + D[1]*J[29] + D[2]*J[47];
    H[12] = D[0]*J[12] + D[1]*J[30] + D[2]*J[48];
    H[18] = D[3];
    H[19] = D[4];
    H[20] = D[5];
    H[21] = D[3]*J[3] + D[4]*J[21];
    H[29] = D[3]*J[11] + D[4]*J[29] + D[5]*J[47];
    H[30] = D[3]*J[12] + D[4]*J[30] + D[5]*J[48];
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
    H[3] = D[0]*J[3] + D[1]*J[21];
    H[11] = D[0]*J[11] + D[1]*J[29] + D[2]*J[47];
    H[12] = D[0]*J[12] + D[1]*J[30] + D[2]*J[48];
    H[13] = D[0]*J[13] + D[1]*J[31] + D[2]*J[49];
    H[14] = D[0]*J[14] + D[1]*J[32] + D[2]*J[50];
    H[18] = D[3];
    H[19] = D[4];
    H[20] = D[5];
    H[21] = D[3]*J[3] + D[4]*J[21];
    H[29] = D[3]*J[11] + D[4]*J[29] + D[5]*J[47];
    H[30] = D[3]*J[12] + D[4]*J[30] + D[5]*J[48];
    H[31] = D[3]*J[13] + D[4]*J[31] + D[5]*J[49];
    H[32] = D[3]*J[14] + D[4]*J[32] + D[5]*J[50];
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
    H[3] = D[0]*J[3] + D[1]*J[21];
    H[11] = D[0]*J[11] + D[1]*J[29] + D[2]*J[47];
    H[12] = D[0]*J[12] + D[1]*J[30] + D[2]*J[48];
    H[13] = D[0]*J[13] + D[1]*J[31] + D[2]*J[49];
    H[14] = D[0]*J[14] + D[1]*J[32] + D[2]*J[50];
    H[15] = D[0]*J[15] + D[1]*J[33] + D[2]*J[51];
    H[16] = D[0]*J[16] + D[1]*J[34] + D[2]*J[52];
    H[18] = D[3];
    H[19] = D[4];
    H[20] = D[5];
    H[21] = D[3]*J[3] + D[4]*J[21];
    H[29] = D[3]*J[11] + D[4]*J[29] + D[5]*J[47];
    H[30] = D[3]*J[12] + D[4]*J[30] + D[5]*J[48];
    H[31] = D[3]*J[13] + D[4]*J[31] + D[5]*J[49];
    H[32] = D[3]*J[14] + D[4]*J[32] + D[5]*J[50];
    H[33] = D[3]*J[15] + D[4]*J[33] + D[5]*J[51];
    H[34] = D[3]*J[16] + D[4]*J[34] + D[5]*J[52];
    (void)D;
    (void)J;
}

/* 76 operations */
static void chain_m7(const double *restrict D, const double *restrict J, double *restrict H)
{
    memset(H, 0, 2 * NS * sizeof(double));
    H[0] = D[0];
    H[1] = D[1];
    H[2] = D[2];
    H[3] = D[0]*J[3] + D[1]*J[21];
    H[11] = D[0]*J[11] + D[1]*J[29] + D[2]*J[47];
    H[12] = D[0]*J[12] + D[1]*J[30] + D[2]*J[48];
    H[13] = D[0]*J[13] + D[1]*J[31] + D[2]*J[49];
    H[14] = D[0]*J[14] + D[1]*J[32] + D[2]*J[50];
    H[15] = D[0]*J[15] + D[1]*J[33] + D[2]*J[51];
    H[16] = D[0]*J[16] + D[1]*J[34] + D[2]*J[52];
    H[17] = D[0]*J[17] + D[1]*J[35] + D[2]*J[53];
    H[18] = D[3];
    H[19] = D[4];
    H[20] = D[5];
    H[21] = D[3]*J[3] + D[4]*J[21];
    H[29] = D[3]*J[11] + D[4]*J[29] + D[5]*J[47];
    H[30] = D[3]*J[12] + D[4]*J[30] + D[5]*J[48];
    H[31] = D[3]*J[13] + D[4]*J[31] + D[5]*J[49];
    H[32] = D[3]*J[14] + D[4]*J[32] + D[5]*J[50];
    H[33] = D[3]*J[15] + D[4]*J[33] + D[5]*J[51];
    H[34] = D[3]*J[16] + D[4]*J[34] + D[5]*J[52];
    H[35] = D[3]*J[17] + D[4]*J[35] + D[5]*J[53];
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

/* Generated measurement model two_legs -- generated, do not edit.
 * Source: two_legs (sha256 74ebde200df4748fb17f6ec1bc5413d0df76746ed49cda5789d047ee3f495776)
 * Generator: gamodel codegen 0.2.0
 * Regenerate with: gamodel generate two_legs
 * Operation counts (C kernels, after cse): markers 350, markers_jacobian 1586, params_jacobian 312, joints 292
 * Measurement (gam_measure_all, 1 / 2 / 3 cameras): 3030 / 4474 / 5918 operations
 * (markers_jacobian + 134 per projection with its Jacobian + the chain rule per marker).
 *
 * Layouts (row-major, per state): markers (N_MARKER, 3); markers_jacobian: positions (N_MARKER, 3)
 * then d/dq (N_MARKER, 3, N_STATE); params_jacobian (N_MARKER, 3, N_PARAM); joints (N_SEGMENT + 1, 3).
 * Cameras: packed rows fx, fy, cx, cy, k1, k2, p1, p2, k3, R (9, row-major), t (3).
 */
#include <math.h>
#include <string.h>

#define NS 17
#define NP 8
#define NM 8
#define NJ 27
#define N_MJ 432
#define N_PJ 192

static const char model_name[] = "two_legs";

/* 204 operations */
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
    const double t44 = p[4]*s11 + q[0];
    const double t45 = s11*s11;
    const double t46 = -t45;
    const double t47 = c11*c11*s10*s10;
    const double t48 = 1.0 + c10*c11;
    const double t49 = t48*t48;
    const double t50 = t49 - t47;
    const double t51 = 1.0/t48;
    const double t52 = 0.5*t51;
    const double t53 = (t46 + t50)*t52;
    const double t54 = q[1] - p[4]*t53;
    const double t55 = c11*s10;
    const double t56 = q[2] - p[4]*t55;
    const double t57 = c12*c13;
    const double t58 = t55*t57;
    const double t59 = c13*s12;
    const double t60 = s11*t59;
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
    out[12] = t44;
    out[13] = t54;
    out[14] = t56;
    out[15] = t44 - ((t46 + t47 + t49)*t52*t59 + s11*s13 + s11*t51*t58)*p[5];
    out[16] = t54 - (t60 - s13*t53 - t58)*p[5];
    out[17] = t56 - ((t45 + t50)*t52*t57 + t51*t55*t60 - s13*t55)*p[5];
    (void)q;
    (void)p;
    (void)out;
}

/* 146 operations */
static void k_markers_1(const double *restrict q, const double *restrict p, double *restrict out)
{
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
    const double t0 = c13*s11;
    const double t1 = 1.0 + c10*c11;
    const double t2 = 1.0/t1;
    const double t3 = c11*s10;
    const double t4 = t2*t3;
    const double t5 = c11*c11*s10*s10;
    const double t6 = s11*s11;
    const double t7 = -t6;
    const double t8 = t1*t1;
    const double t9 = 0.5*t2;
    const double t10 = (t5 + t7 + t8)*t9;
    const double t11 = c12*t0*t4 + c13*s12*t10 + s11*s13;
    const double t12 = s13*s14;
    const double t13 = c12*t12 - c14*s12;
    const double t14 = t13*t3;
    const double t15 = c12*c14 + s12*t12;
    const double t16 = s11*t14*t2 + t10*t15 - s14*t0;
    const double t17 = c15*t11 + s15*t16;
    const double t18 = p[4]*s11 + q[0] - p[5]*t11 - p[6]*t17;
    const double t19 = c13*t3;
    const double t20 = t8 - t5;
    const double t21 = (t20 + t7)*t9;
    const double t22 = s12*t0;
    const double t23 = t22 - c12*t19 - s13*t21;
    const double t24 = s11*t15;
    const double t25 = c13*s14*t21 + t24 - t14;
    const double t26 = c15*t23 + s15*t25;
    const double t27 = q[1] - p[4]*t21 - p[5]*t23 - p[6]*t26;
    const double t28 = (t20 + t6)*t9;
    const double t29 = c12*c13*t28 + t22*t4 - s13*t3;
    const double t30 = s14*t19 + t13*t28 + t24*t4;
    const double t31 = c15*t29 + s15*t30;
    const double t32 = q[2] - p[4]*t3 - p[5]*t29 - p[6]*t31;
    const double t33 = c15*t16 - s15*t11;
    const double t34 = 0.8799890002062457*p[7];
    const double t35 = 0.47499406261132576*p[7];
    const double t36 = c15*t25 - s15*t23;
    const double t37 = c15*t30 - s15*t29;
    out[18] = t18;
    out[19] = t27;
    out[20] = t32;
    out[21] = (c16*t33 - s16*t17)*t34 + t18 - (c16*t17 + s16*t33)*t35;
    out[22] = (c16*t36 - s16*t26)*t34 + t27 - (c16*t26 + s16*t36)*t35;
    out[23] = (c16*t37 - s16*t31)*t34 + t32 - (c16*t31 + s16*t37)*t35;
    (void)q;
    (void)p;
    (void)out;
}

/* 901 operations */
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
    const double t81 = p[4]*s11 + q[0];
    const double t82 = s11*s11;
    const double t83 = -t82;
    const double t84 = c11*c11;
    const double t85 = s10*s10;
    const double t86 = t84*t85;
    const double t87 = c10*c11;
    const double t88 = 1.0 + t87;
    const double t89 = t88*t88;
    const double t90 = t89 - t86;
    const double t91 = t83 + t90;
    const double t92 = 1.0/t88;
    const double t93 = 0.5*t92;
    const double t94 = t91*t93;
    const double t95 = q[1] - p[4]*t94;
    const double t96 = c11*s10;
    const double t97 = q[2] - p[4]*t96;
    const double t98 = c13*s11;
    const double t99 = c12*t98;
    const double t100 = t92*t96;
    const double t101 = t100*t99;
    const double t102 = s11*s13;
    const double t103 = t83 + t86 + t89;
    const double t104 = c13*s12;
    const double t105 = t104*t93;
    const double t106 = c12*c13;
    const double t107 = s12*t98;
    const double t108 = s13*t96;
    const double t109 = t82 + t90;
    const double t110 = t106*t93;
    const double t111 = t100*t107;
    const double t112 = c3*t5;
    const double t113 = t11*t112;
    const double t114 = c4*t7;
    const double t115 = (t112 - t114)*t11;
    const double t116 = t115 - t113;
    const double t117 = p[0]*t116;
    const double t118 = 1.0/t8;
    const double t119 = t118*t15;
    const double t120 = 0.5*t119;
    const double t121 = s3*t2;
    const double t122 = 2.0*c3*t121;
    const double t123 = -2.0*s3*t114;
    const double t124 = (t123 - t122)*t12;
    const double t125 = t10*t120 + t124;
    const double t126 = p[0]*t125;
    const double t127 = s4*t118;
    const double t128 = c3*t127;
    const double t129 = 0.5*t128;
    const double t130 = 2.0*s4;
    const double t131 = c4*t130;
    const double t132 = -t131;
    const double t133 = t1*t131;
    const double t134 = -c3*t130*t7;
    const double t135 = t133 + t134;
    const double t136 = (t132 + t135)*t12 + t10*t129;
    const double t137 = p[0]*t136;
    const double t138 = t11*t3;
    const double t139 = (t3 - c3*t114)*t11;
    const double t140 = t138 - t139;
    const double t141 = p[0]*t140;
    const double t142 = s3*s4;
    const double t143 = t142*t6;
    const double t144 = t11*t143;
    const double t145 = (t142*t7 + t143)*t11;
    const double t146 = t144 - t145;
    const double t147 = p[0]*t146;
    const double t148 = s4*t11;
    const double t149 = t127*t3 + t148*t6;
    const double t150 = (t122 + t123)*t12 + t120*t23;
    const double t151 = t149*t27 + t150*t22;
    const double t152 = -p[1]*t151;
    const double t153 = s3*t5;
    const double t154 = (t121 - t153)*t11 + t118*t153*t6;
    const double t155 = (t132 + t134 - t133)*t12 + t129*t23;
    const double t156 = t154*t27 + t155*t22 - s6*t116;
    const double t157 = t117 - p[1]*t156;
    const double t158 = t24*t27 - t35;
    const double t159 = -p[1]*t158;
    const double t160 = t17 - c5*t19*t21 - s5*s6*t24;
    const double t161 = -p[1]*t160;
    const double t162 = t139 - t138;
    const double t163 = t162*t27 - s6*t125;
    const double t164 = t126 - p[1]*t163;
    const double t165 = t145 - t144;
    const double t166 = t113 - t115;
    const double t167 = t165*t27 + t166*t22 - s6*t136;
    const double t168 = t137 - p[1]*t167;
    const double t169 = t15*t22 + t18;
    const double t170 = -p[1]*t169;
    const double t171 = c6*t13;
    const double t172 = s5*t21;
    const double t173 = c5*t32 - t171 - t172;
    const double t174 = -p[1]*t173;
    const double t175 = 0.5*t33;
    const double t176 = t119*t175 + t124;
    const double t177 = t149*t22 + t176*t27 - s6*t140;
    const double t178 = t141 - p[1]*t177;
    const double t179 = (t131 + t135)*t12 + t128*t175;
    const double t180 = t154*t22 + t179*t27 - s6*t146;
    const double t181 = t147 - p[1]*t180;
    const double t182 = t20 - t22*t34;
    const double t183 = -p[1]*t182;
    const double t184 = c6*t15;
    const double t185 = -c5*s6*t34 - t172*t19 - t184;
    const double t186 = -p[1]*t185;
    const double t187 = t149*t41 + t150*t47;
    const double t188 = c8*t151 + s8*t187;
    const double t189 = t152 - p[2]*t188;
    const double t190 = t116*t53 + t154*t41 + t155*t47;
    const double t191 = c8*t156 + s8*t190;
    const double t192 = t157 - p[2]*t191;
    const double t193 = -t45 - t46;
    const double t194 = t15*t193;
    const double t195 = t148*t194 + t24*t41;
    const double t196 = c8*t158 + s8*t195;
    const double t197 = t159 - p[2]*t196;
    const double t198 = c6*t24*t44 + s7*t21 + t17*t19*t39;
    const double t199 = c8*t160 + s8*t198;
    const double t200 = t161 - p[2]*t199;
    const double t201 = s6*t46 + t44;
    const double t202 = t15*t201;
    const double t203 = s6*t40 - t39;
    const double t204 = t148*t202 + t203*t24 - c7*t17;
    const double t205 = p[2]*s8;
    const double t206 = -t204*t205;
    const double t207 = -p[2]*t64;
    const double t208 = t125*t53 + t162*t41;
    const double t209 = c8*t163 + s8*t208;
    const double t210 = t164 - p[2]*t209;
    const double t211 = t136*t53 + t165*t41 + t166*t47;
    const double t212 = c8*t167 + s8*t211;
    const double t213 = t168 - p[2]*t212;
    const double t214 = t42 - t194;
    const double t215 = c8*t169 + s8*t214;
    const double t216 = t170 - p[2]*t215;
    const double t217 = t17*t44;
    const double t218 = t217 - s7*t28 - t184*t39;
    const double t219 = c8*t173 + s8*t218;
    const double t220 = t174 - p[2]*t219;
    const double t221 = s4*t203;
    const double t222 = c7*t171 + t221 - t202;
    const double t223 = s8*t222;
    const double t224 = -p[2]*t223;
    const double t225 = -p[2]*t72;
    const double t226 = t140*t53 + t149*t47 + t176*t41;
    const double t227 = c8*t177 + s8*t226;
    const double t228 = t178 - p[2]*t227;
    const double t229 = t146*t53 + t154*t47 + t179*t41;
    const double t230 = c8*t180 + s8*t229;
    const double t231 = t181 - p[2]*t230;
    const double t232 = t193*t34 + t43;
    const double t233 = c8*t182 + s8*t232;
    const double t234 = t183 - p[2]*t233;
    const double t235 = c6*t34*t39 + t19*t217 - s7*t32;
    const double t236 = c8*t185 + s8*t235;
    const double t237 = t186 - p[2]*t236;
    const double t238 = c7*t184 + t19*t221 + t201*t34;
    const double t239 = -t205*t238;
    const double t240 = -p[2]*t76;
    const double t241 = c8*t187 - s8*t151;
    const double t242 = c8*t190 - s8*t156;
    const double t243 = c8*t195 - s8*t158;
    const double t244 = c8*t198 - s8*t160;
    const double t245 = c9*s8;
    const double t246 = s9*t204;
    const double t247 = c8*c9;
    const double t248 = -t38 - t49;
    const double t249 = -t69;
    const double t250 = c8*t208 - s8*t163;
    const double t251 = c8*t211 - s8*t167;
    const double t252 = c8*t214 - s8*t169;
    const double t253 = c8*t218 - s8*t173;
    const double t254 = -t52 - t56;
    const double t255 = -t73;
    const double t256 = c8*t226 - s8*t177;
    const double t257 = c8*t229 - s8*t180;
    const double t258 = c8*t232 - s8*t182;
    const double t259 = c8*t235 - s8*t185;
    const double t260 = s9*t238;
    const double t261 = -t59 - t61;
    const double t262 = -t80;
    const double t263 = c10*t82;
    const double t264 = t263*t92;
    const double t265 = c11*t88;
    const double t266 = (t263 - t265)*t92;
    const double t267 = t266 - t264;
    const double t268 = -p[4]*t267;
    const double t269 = 1.0/t89;
    const double t270 = t269*t96;
    const double t271 = 0.5*t270;
    const double t272 = s10*t84;
    const double t273 = 2.0*c10*t272;
    const double t274 = -2.0*s10*t265;
    const double t275 = (t274 - t273)*t93;
    const double t276 = t271*t91 + t275;
    const double t277 = -p[4]*t276;
    const double t278 = s11*t269;
    const double t279 = c10*t278;
    const double t280 = 0.5*t279;
    const double t281 = 2.0*s11;
    const double t282 = c11*t281;
    const double t283 = -t282;
    const double t284 = t282*t85;
    const double t285 = -c10*t281*t88;
    const double t286 = t284 + t285;
    const double t287 = (t283 + t286)*t93 + t280*t91;
    const double t288 = -p[4]*t287;
    const double t289 = t86*t92;
    const double t290 = (t86 - c10*t265)*t92;
    const double t291 = t289 - t290;
    const double t292 = -p[4]*t291;
    const double t293 = s10*s11;
    const double t294 = t87*t92;
    const double t295 = t293*t294;
    const double t296 = (t293*t87 + t293*t88)*t92;
    const double t297 = t295 - t296;
    const double t298 = -p[4]*t297;
    const double t299 = s11*t294 + t278*t86;
    const double t300 = 0.5*t103;
    const double t301 = s10*t82;
    const double t302 = (t272 - t301)*t92 + t269*t301*t87;
    const double t303 = s13*t93;
    const double t304 = c13*t96;
    const double t305 = s12*t102;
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
    out[12] = t81;
    out[13] = t95;
    out[14] = t97;
    out[15] = t81 - (t101 + t102 + t103*t105)*p[5];
    out[16] = t95 - (t107 - s13*t94 - t106*t96)*p[5];
    out[17] = t97 - (t109*t110 + t111 - t108)*p[5];
    out[24] = 1.0;
    out[28] = t117;
    out[42] = 1.0;
    out[44] = t126;
    out[45] = t137;
    out[60] = 1.0;
    out[61] = t141;
    out[62] = t147;
    out[75] = 1.0;
    out[78] = t152;
    out[79] = t157;
    out[80] = t159;
    out[81] = t161;
    out[93] = 1.0;
    out[95] = t164;
    out[96] = t168;
    out[97] = t170;
    out[98] = t174;
    out[111] = 1.0;
    out[112] = t178;
    out[113] = t181;
    out[114] = t183;
    out[115] = t186;
    out[126] = 1.0;
    out[129] = t189;
    out[130] = t192;
    out[131] = t197;
    out[132] = t200;
    out[133] = t206;
    out[134] = t207;
    out[144] = 1.0;
    out[146] = t210;
    out[147] = t213;
    out[148] = t216;
    out[149] = t220;
    out[150] = t224;
    out[151] = t225;
    out[162] = 1.0;
    out[163] = t228;
    out[164] = t231;
    out[165] = t234;
    out[166] = t237;
    out[167] = t239;
    out[168] = t240;
    out[177] = 1.0;
    out[180] = (c9*t241 - s9*t188)*t67 + t189 - (c9*t188 + s9*t241)*t70;
    out[181] = (c9*t242 - s9*t191)*t67 + t192 - (c9*t191 + s9*t242)*t70;
    out[182] = (c9*t243 - s9*t196)*t67 + t197 - (c9*t196 + s9*t243)*t70;
    out[183] = (c9*t244 - s9*t199)*t67 + t200 - (c9*t199 + s9*t244)*t70;
    out[184] = (t204*t247 - s8*t246)*t67 + t206 - (c8*t246 + t204*t245)*t70;
    out[185] = (c9*t248 + t249)*t67 + t207 - (s9*t248 + t65)*t70;
    out[186] = (t249 - t68)*t67 - t66*t70;
    out[195] = 1.0;
    out[197] = (c9*t250 - s9*t209)*t67 + t210 - (c9*t209 + s9*t250)*t70;
    out[198] = (c9*t251 - s9*t212)*t67 + t213 - (c9*t212 + s9*t251)*t70;
    out[199] = (c9*t252 - s9*t215)*t67 + t216 - (c9*t215 + s9*t252)*t70;
    out[200] = (c9*t253 - s9*t219)*t67 + t220 - (c9*t219 + s9*t253)*t70;
    out[201] = (t222*t247 - s9*t223)*t67 + t224 - (c8*s9*t222 + c9*t223)*t70;
    out[202] = (c9*t254 + t255)*t67 + t225 - (s9*t254 + t74)*t70;
    out[203] = (t255 - t71)*t67 - t70*t75;
    out[213] = 1.0;
    out[214] = (c9*t256 - s9*t227)*t67 + t228 - (c9*t227 + s9*t256)*t70;
    out[215] = (c9*t257 - s9*t230)*t67 + t231 - (c9*t230 + s9*t257)*t70;
    out[216] = (c9*t258 - s9*t233)*t67 + t234 - (c9*t233 + s9*t258)*t70;
    out[217] = (c9*t259 - s9*t236)*t67 + t237 - (c9*t236 + s9*t259)*t70;
    out[218] = (t238*t247 - s8*t260)*t67 + t239 - (c8*t260 + t238*t245)*t70;
    out[219] = (c9*t261 + t262)*t67 + t240 - (s9*t261 + t77)*t70;
    out[220] = (t262 - t79)*t67 - t70*t78;
    out[228] = 1.0;
    out[239] = t268;
    out[246] = 1.0;
    out[255] = t277;
    out[256] = t288;
    out[264] = 1.0;
    out[272] = t292;
    out[273] = t298;
    out[279] = 1.0;
    out[289] = -(((t273 + t274)*t93 + t270*t300)*t104 + t106*t299)*p[5];
    out[290] = t268 - (((t283 + t285 - t284)*t93 + t279*t300)*t104 + t106*t302 - s13*t267)*p[5];
    out[291] = -(t103*t110 - t111)*p[5];
    out[292] = -(t98 - c12*t100*t102 - s12*t103*t303)*p[5];
    out[297] = 1.0;
    out[306] = t277 - ((t290 - t289)*t106 - s13*t276)*p[5];
    out[307] = t288 - ((t264 - t266)*t104 + (t296 - t295)*t106 - s13*t287)*p[5];
    out[308] = -(s12*t304 + t99)*p[5];
    out[309] = -(c12*t108 - c13*t94 - t305)*p[5];
    out[315] = 1.0;
    out[323] = t292 - ((t109*t271 + t275)*t106 + t104*t299 - s13*t291)*p[5];
    out[324] = t298 - (((t282 + t286)*t93 + t109*t280)*t106 + t104*t302 - s13*t297)*p[5];
    out[325] = -(t101 - t105*t109)*p[5];
    out[326] = -(-c12*t109*t303 - t100*t305 - t304)*p[5];
    (void)q;
    (void)p;
    (void)out;
}

/* 685 operations */
static void k_markers_jacobian_1(const double *restrict q, const double *restrict p, double *restrict out)
{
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
    const double t0 = c13*s11;
    const double t1 = c12*t0;
    const double t2 = c10*c11;
    const double t3 = 1.0 + t2;
    const double t4 = 1.0/t3;
    const double t5 = c11*s10;
    const double t6 = t4*t5;
    const double t7 = t1*t6;
    const double t8 = s11*s13;
    const double t9 = c13*s12;
    const double t10 = c11*c11;
    const double t11 = s10*s10;
    const double t12 = t10*t11;
    const double t13 = s11*s11;
    const double t14 = t3*t3;
    const double t15 = t14 - t13;
    const double t16 = t12 + t15;
    const double t17 = 0.5*t4;
    const double t18 = t16*t17;
    const double t19 = t18*t9 + t7 + t8;
    const double t20 = c15*t19;
    const double t21 = c12*s14;
    const double t22 = c14*s12;
    const double t23 = s13*t21 - t22;
    const double t24 = s11*t23;
    const double t25 = t24*t6;
    const double t26 = s12*s14;
    const double t27 = s13*t26;
    const double t28 = c12*c14;
    const double t29 = t27 + t28;
    const double t30 = t18*t29 + t25 - s14*t0;
    const double t31 = s15*t30;
    const double t32 = t20 + t31;
    const double t33 = p[4]*s11 + q[0] - p[5]*t19 - p[6]*t32;
    const double t34 = c12*c13;
    const double t35 = -t12;
    const double t36 = t15 + t35;
    const double t37 = t17*t36;
    const double t38 = s13*t37;
    const double t39 = s12*t0;
    const double t40 = t39 - t34*t5 - t38;
    const double t41 = c15*t40;
    const double t42 = c13*s14;
    const double t43 = s11*t29;
    const double t44 = t37*t42 + t43 - t23*t5;
    const double t45 = s15*t44;
    const double t46 = t41 + t45;
    const double t47 = q[1] - p[4]*t37 - p[5]*t40 - p[6]*t46;
    const double t48 = s13*t5;
    const double t49 = t13 + t14 + t35;
    const double t50 = t17*t49;
    const double t51 = t39*t6;
    const double t52 = t34*t50 + t51 - t48;
    const double t53 = c15*t52;
    const double t54 = t23*t50 + t42*t5 + t43*t6;
    const double t55 = s15*t54;
    const double t56 = t53 + t55;
    const double t57 = q[2] - p[4]*t5 - p[5]*t52 - p[6]*t56;
    const double t58 = c15*t30 - s15*t19;
    const double t59 = c16*t58;
    const double t60 = t59 - s16*t32;
    const double t61 = 0.8799890002062457*p[7];
    const double t62 = c16*t32;
    const double t63 = s16*t58;
    const double t64 = 0.47499406261132576*p[7];
    const double t65 = c15*t44 - s15*t40;
    const double t66 = c16*t65;
    const double t67 = t66 - s16*t46;
    const double t68 = c16*t46;
    const double t69 = s16*t65;
    const double t70 = c15*t54 - s15*t52;
    const double t71 = c16*t70;
    const double t72 = t71 - s16*t56;
    const double t73 = c16*t56;
    const double t74 = s16*t70;
    const double t75 = 1.0/t14;
    const double t76 = s11*t75;
    const double t77 = s11*t2;
    const double t78 = t4*t77;
    const double t79 = t12*t76 + t78;
    const double t80 = c13*t79;
    const double t81 = 0.5*t16;
    const double t82 = t5*t75;
    const double t83 = s10*t10;
    const double t84 = 2.0*c10;
    const double t85 = t83*t84;
    const double t86 = c11*t3;
    const double t87 = -2.0*s10*t86;
    const double t88 = (t85 + t87)*t17 + t81*t82;
    const double t89 = c12*t80 + t88*t9;
    const double t90 = t23*t79 + t29*t88;
    const double t91 = c15*t89 + s15*t90;
    const double t92 = -p[5]*t89 - p[6]*t91;
    const double t93 = c10*t13;
    const double t94 = (t83 - s10*t13)*t4 + t82*t93;
    const double t95 = t4*t93;
    const double t96 = (t93 - t86)*t4;
    const double t97 = t96 - t95;
    const double t98 = c10*t76;
    const double t99 = 2.0*c11*s11;
    const double t100 = t11*t99;
    const double t101 = s11*t3;
    const double t102 = -t101*t84;
    const double t103 = t102 - t99;
    const double t104 = (t103 - t100)*t17 + t81*t98;
    const double t105 = t104*t9 + t34*t94 - s13*t97;
    const double t106 = t104*t29 + t23*t94 + t42*t97;
    const double t107 = c15*t105 + s15*t106;
    const double t108 = -p[4]*t97 - p[5]*t105 - p[6]*t107;
    const double t109 = t18*t34 - t51;
    const double t110 = -t27 - t28;
    const double t111 = t110*t5;
    const double t112 = s11*t4;
    const double t113 = t111*t112 + t18*t23;
    const double t114 = c15*t109 + s15*t113;
    const double t115 = -p[5]*t109 - p[6]*t114;
    const double t116 = t0 - c12*t6*t8 - s12*s13*t18;
    const double t117 = c13*t18*t26 + s14*t8 + t0*t21*t6;
    const double t118 = c15*t116 + s15*t117;
    const double t119 = -p[5]*t116 - p[6]*t118;
    const double t120 = s13*t28 + t26;
    const double t121 = t120*t5;
    const double t122 = s13*t22 - t21;
    const double t123 = t112*t121 + t122*t18 - c14*t0;
    const double t124 = p[6]*s15;
    const double t125 = -t123*t124;
    const double t126 = -p[6]*t58;
    const double t127 = t12*t4;
    const double t128 = (t12 - c10*t86)*t4;
    const double t129 = t128 - t127;
    const double t130 = 0.5*t36;
    const double t131 = (t87 - t85)*t17;
    const double t132 = t130*t82 + t131;
    const double t133 = t129*t34 - s13*t132;
    const double t134 = t129*t23 + t132*t42;
    const double t135 = c15*t133 + s15*t134;
    const double t136 = -p[4]*t132 - p[5]*t133 - p[6]*t135;
    const double t137 = (t100 + t103)*t17 + t130*t98;
    const double t138 = s10*t78;
    const double t139 = (s10*t101 + s10*t77)*t4;
    const double t140 = t139 - t138;
    const double t141 = t95 - t96;
    const double t142 = t140*t34 + t141*t9 - s13*t137;
    const double t143 = t137*t42 + t140*t23 + t141*t29;
    const double t144 = c15*t142 + s15*t143;
    const double t145 = -p[4]*t137 - p[5]*t142 - p[6]*t144;
    const double t146 = t1 + t5*t9;
    const double t147 = t24 - t111;
    const double t148 = c15*t146 + s15*t147;
    const double t149 = -p[5]*t146 - p[6]*t148;
    const double t150 = c13*t37;
    const double t151 = s12*t8;
    const double t152 = c12*t48 - t150 - t151;
    const double t153 = c13*t5;
    const double t154 = t0*t26;
    const double t155 = t154 - s14*t38 - t153*t21;
    const double t156 = c15*t152 + s15*t155;
    const double t157 = -p[5]*t152 - p[6]*t156;
    const double t158 = s11*t122;
    const double t159 = c14*t150 + t158 - t121;
    const double t160 = -t124*t159;
    const double t161 = -p[6]*t65;
    const double t162 = 0.5*t49;
    const double t163 = t131 + t162*t82;
    const double t164 = t127 - t128;
    const double t165 = s12*t80 + t163*t34 - s13*t164;
    const double t166 = t163*t23 + t164*t42 + t29*t79;
    const double t167 = c15*t165 + s15*t166;
    const double t168 = -p[4]*t164 - p[5]*t165 - p[6]*t167;
    const double t169 = (t100 + t102 + t99)*t17 + t162*t98;
    const double t170 = t138 - t139;
    const double t171 = t169*t34 + t9*t94 - s13*t170;
    const double t172 = t169*t23 + t170*t42 + t29*t94;
    const double t173 = c15*t171 + s15*t172;
    const double t174 = -p[4]*t170 - p[5]*t171 - p[6]*t173;
    const double t175 = t7 - t50*t9;
    const double t176 = t110*t50 + t25;
    const double t177 = c15*t175 + s15*t176;
    const double t178 = -p[5]*t175 - p[6]*t177;
    const double t179 = -c12*s13*t50 - t151*t6 - t153;
    const double t180 = c13*t21*t50 + t154*t6 - s14*t48;
    const double t181 = c15*t179 + s15*t180;
    const double t182 = -p[5]*t179 - p[6]*t181;
    const double t183 = c14*t153 + t120*t50 + t158*t6;
    const double t184 = -t124*t183;
    const double t185 = -p[6]*t70;
    const double t186 = c15*t90 - s15*t89;
    const double t187 = c15*t106 - s15*t105;
    const double t188 = c15*t113 - s15*t109;
    const double t189 = c15*t117 - s15*t116;
    const double t190 = c16*s15;
    const double t191 = s16*t123;
    const double t192 = c15*c16;
    const double t193 = -t20 - t31;
    const double t194 = -t63;
    const double t195 = c15*t134 - s15*t133;
    const double t196 = c15*t143 - s15*t142;
    const double t197 = c15*t147 - s15*t146;
    const double t198 = c15*t155 - s15*t152;
    const double t199 = s16*t159;
    const double t200 = -t41 - t45;
    const double t201 = -t69;
    const double t202 = c15*t166 - s15*t165;
    const double t203 = c15*t172 - s15*t171;
    const double t204 = c15*t176 - s15*t175;
    const double t205 = c15*t180 - s15*t179;
    const double t206 = s16*t183;
    const double t207 = -t53 - t55;
    const double t208 = -t74;
    out[18] = t33;
    out[19] = t47;
    out[20] = t57;
    out[21] = t33 + t60*t61 - (t62 + t63)*t64;
    out[22] = t47 + t61*t67 - (t68 + t69)*t64;
    out[23] = t57 + t61*t72 - (t73 + t74)*t64;
    out[330] = 1.0;
    out[340] = t92;
    out[341] = t108;
    out[342] = t115;
    out[343] = t119;
    out[344] = t125;
    out[345] = t126;
    out[348] = 1.0;
    out[357] = t136;
    out[358] = t145;
    out[359] = t149;
    out[360] = t157;
    out[361] = t160;
    out[362] = t161;
    out[366] = 1.0;
    out[374] = t168;
    out[375] = t174;
    out[376] = t178;
    out[377] = t182;
    out[378] = t184;
    out[379] = t185;
    out[381] = 1.0;
    out[391] = (c16*t186 - s16*t91)*t61 + t92 - (c16*t91 + s16*t186)*t64;
    out[392] = (c16*t187 - s16*t107)*t61 + t108 - (c16*t107 + s16*t187)*t64;
    out[393] = (c16*t188 - s16*t114)*t61 + t115 - (c16*t114 + s16*t188)*t64;
    out[394] = (c16*t189 - s16*t118)*t61 + t119 - (c16*t118 + s16*t189)*t64;
    out[395] = (t123*t192 - s15*t191)*t61 + t125 - (c15*t191 + t123*t190)*t64;
    out[396] = (c16*t193 + t194)*t61 + t126 - (s16*t193 + t59)*t64;
    out[397] = (t194 - t62)*t61 - t60*t64;
    out[399] = 1.0;
    out[408] = (c16*t195 - s16*t135)*t61 + t136 - (c16*t135 + s16*t195)*t64;
    out[409] = (c16*t196 - s16*t144)*t61 + t145 - (c16*t144 + s16*t196)*t64;
    out[410] = (c16*t197 - s16*t148)*t61 + t149 - (c16*t148 + s16*t197)*t64;
    out[411] = (c16*t198 - s16*t156)*t61 + t157 - (c16*t156 + s16*t198)*t64;
    out[412] = (t159*t192 - s15*t199)*t61 + t160 - (c15*t199 + t159*t190)*t64;
    out[413] = (c16*t200 + t201)*t61 + t161 - (s16*t200 + t66)*t64;
    out[414] = (t201 - t68)*t61 - t64*t67;
    out[417] = 1.0;
    out[425] = (c16*t202 - s16*t167)*t61 + t168 - (c16*t167 + s16*t202)*t64;
    out[426] = (c16*t203 - s16*t173)*t61 + t174 - (c16*t173 + s16*t203)*t64;
    out[427] = (c16*t204 - s16*t177)*t61 + t178 - (c16*t177 + s16*t204)*t64;
    out[428] = (c16*t205 - s16*t181)*t61 + t182 - (c16*t181 + s16*t205)*t64;
    out[429] = (t183*t192 - s15*t206)*t61 + t184 - (c15*t206 + t183*t190)*t64;
    out[430] = (c16*t207 + t208)*t61 + t185 - (s16*t207 + t71)*t64;
    out[431] = (t208 - t73)*t61 - t64*t72;
    (void)q;
    (void)p;
    (void)out;
}

/* 181 operations */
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
    const double t40 = s11*s11;
    const double t41 = -t40;
    const double t42 = c11*c11*s10*s10;
    const double t43 = 1.0 + c10*c11;
    const double t44 = t43*t43;
    const double t45 = t44 - t42;
    const double t46 = 1.0/t43;
    const double t47 = 0.5*t46;
    const double t48 = (t41 + t45)*t47;
    const double t49 = -t48;
    const double t50 = c11*s10;
    const double t51 = -t50;
    const double t52 = c12*c13;
    const double t53 = t50*t52;
    const double t54 = c13*s12;
    const double t55 = s11*t54;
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
    out[50] = t29;
    out[56] = t9;
    out[57] = t19;
    out[58] = t33;
    out[64] = t10;
    out[65] = t22;
    out[66] = t36;
    out[72] = t0;
    out[73] = t15;
    out[74] = t29;
    out[75] = 0.8799890002062457*(c9*t37 - s9*t28) - 0.47499406261132576*(c9*t28 + s9*t37);
    out[80] = t9;
    out[81] = t19;
    out[82] = t33;
    out[83] = 0.8799890002062457*(c9*t38 - s9*t32) - 0.47499406261132576*(c9*t32 + s9*t38);
    out[88] = t10;
    out[89] = t22;
    out[90] = t36;
    out[91] = 0.8799890002062457*(c9*t39 - s9*t35) - 0.47499406261132576*(c9*t35 + s9*t39);
    out[100] = s11;
    out[108] = t49;
    out[116] = t51;
    out[124] = s11;
    out[125] = -((t41 + t42 + t44)*t47*t54 + s11*s13 + s11*t46*t53);
    out[132] = t49;
    out[133] = -(t55 - s13*t48 - t53);
    out[140] = t51;
    out[141] = -((t40 + t45)*t47*t52 + t46*t50*t55 - s13*t50);
    (void)q;
    (void)p;
    (void)out;
}

/* 131 operations */
static void k_params_jacobian_1(const double *restrict q, const double *restrict p, double *restrict out)
{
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
    const double t0 = c13*s11;
    const double t1 = 1.0 + c10*c11;
    const double t2 = 1.0/t1;
    const double t3 = c11*s10;
    const double t4 = t2*t3;
    const double t5 = c11*c11*s10*s10;
    const double t6 = s11*s11;
    const double t7 = t1*t1;
    const double t8 = t7 - t6;
    const double t9 = 0.5*t2;
    const double t10 = (t5 + t8)*t9;
    const double t11 = c12*t0*t4 + c13*s12*t10 + s11*s13;
    const double t12 = -t11;
    const double t13 = s13*s14;
    const double t14 = c12*t13 - c14*s12;
    const double t15 = t14*t3;
    const double t16 = c12*c14 + s12*t13;
    const double t17 = s11*t15*t2 + t10*t16 - s14*t0;
    const double t18 = c15*t11 + s15*t17;
    const double t19 = -t18;
    const double t20 = -t5;
    const double t21 = (t20 + t8)*t9;
    const double t22 = -t21;
    const double t23 = c13*t3;
    const double t24 = s12*t0;
    const double t25 = t24 - c12*t23 - s13*t21;
    const double t26 = -t25;
    const double t27 = s11*t16;
    const double t28 = c13*s14*t21 + t27 - t15;
    const double t29 = c15*t25 + s15*t28;
    const double t30 = -t29;
    const double t31 = -t3;
    const double t32 = (t20 + t6 + t7)*t9;
    const double t33 = c12*c13*t32 + t24*t4 - s13*t3;
    const double t34 = -t33;
    const double t35 = s14*t23 + t14*t32 + t27*t4;
    const double t36 = c15*t33 + s15*t35;
    const double t37 = -t36;
    const double t38 = c15*t17 - s15*t11;
    const double t39 = c15*t28 - s15*t25;
    const double t40 = c15*t35 - s15*t33;
    out[148] = s11;
    out[149] = t12;
    out[150] = t19;
    out[156] = t22;
    out[157] = t26;
    out[158] = t30;
    out[164] = t31;
    out[165] = t34;
    out[166] = t37;
    out[172] = s11;
    out[173] = t12;
    out[174] = t19;
    out[175] = 0.8799890002062457*(c16*t38 - s16*t18) - 0.47499406261132576*(c16*t18 + s16*t38);
    out[180] = t22;
    out[181] = t26;
    out[182] = t30;
    out[183] = 0.8799890002062457*(c16*t39 - s16*t29) - 0.47499406261132576*(c16*t29 + s16*t39);
    out[188] = t31;
    out[189] = t34;
    out[190] = t37;
    out[191] = 0.8799890002062457*(c16*t40 - s16*t36) - 0.47499406261132576*(c16*t36 + s16*t40);
    (void)q;
    (void)p;
    (void)out;
}

/* 292 operations */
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
    const double t44 = p[4]*s11 + q[0];
    const double t45 = c11*c11*s10*s10;
    const double t46 = -t45;
    const double t47 = s11*s11;
    const double t48 = 1.0 + c10*c11;
    const double t49 = t48*t48;
    const double t50 = t49 - t47;
    const double t51 = 1.0/t48;
    const double t52 = 0.5*t51;
    const double t53 = (t46 + t50)*t52;
    const double t54 = q[1] - p[4]*t53;
    const double t55 = c11*s10;
    const double t56 = q[2] - p[4]*t55;
    const double t57 = c13*s11;
    const double t58 = t51*t55;
    const double t59 = (t45 + t50)*t52;
    const double t60 = c12*t57*t58 + c13*s12*t59 + s11*s13;
    const double t61 = t44 - p[5]*t60;
    const double t62 = c13*t55;
    const double t63 = s12*t57;
    const double t64 = t63 - c12*t62 - s13*t53;
    const double t65 = t54 - p[5]*t64;
    const double t66 = (t46 + t47 + t49)*t52;
    const double t67 = c12*c13*t66 + t58*t63 - s13*t55;
    const double t68 = t56 - p[5]*t67;
    const double t69 = s13*s14;
    const double t70 = c12*t69 - c14*s12;
    const double t71 = t55*t70;
    const double t72 = c12*c14 + s12*t69;
    const double t73 = s11*t51*t71 + t59*t72 - s14*t57;
    const double t74 = c15*t60 + s15*t73;
    const double t75 = t61 - p[6]*t74;
    const double t76 = s11*t72;
    const double t77 = c13*s14*t53 + t76 - t71;
    const double t78 = c15*t64 + s15*t77;
    const double t79 = t65 - p[6]*t78;
    const double t80 = s14*t62 + t58*t76 + t66*t70;
    const double t81 = c15*t67 + s15*t80;
    const double t82 = t68 - p[6]*t81;
    const double t83 = c15*t73 - s15*t60;
    const double t84 = 0.8799890002062457*p[7];
    const double t85 = 0.47499406261132576*p[7];
    const double t86 = c15*t77 - s15*t64;
    const double t87 = c15*t80 - s15*t67;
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
    out[15] = t44;
    out[16] = t54;
    out[17] = t56;
    out[18] = t61;
    out[19] = t65;
    out[20] = t68;
    out[21] = t75;
    out[22] = t79;
    out[23] = t82;
    out[24] = (c16*t83 - s16*t74)*t84 + t75 - (c16*t74 + s16*t83)*t85;
    out[25] = (c16*t86 - s16*t78)*t84 + t79 - (c16*t78 + s16*t86)*t85;
    out[26] = (c16*t87 - s16*t81)*t84 + t82 - (c16*t81 + s16*t87)*t85;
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
    H[3] = D[1]*J[20] + D[2]*J[37];
    H[4] = D[0]*J[4] + D[1]*J[21] + D[2]*J[38];
    H[17] = D[3];
    H[18] = D[4];
    H[19] = D[5];
    H[20] = D[4]*J[20] + D[5]*J[37];
    H[21] = D[3]*J[4] + D[4]*J[21] + D[5]*J[38];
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
    H[3] = D[0]*J[3] + D[1]*J[20] + D[2]*J[37];
    H[4] = D[0]*J[4] + D[1]*J[21] + D[2]*J[38];
    H[5] = D[0]*J[5] + D[1]*J[22] + D[2]*J[39];
    H[6] = D[0]*J[6] + D[1]*J[23] + D[2]*J[40];
    H[17] = D[3];
    H[18] = D[4];
    H[19] = D[5];
    H[20] = D[3]*J[3] + D[4]*J[20] + D[5]*J[37];
    H[21] = D[3]*J[4] + D[4]*J[21] + D[5]*J[38];
    H[22] = D[3]*J[5] + D[4]*J[22] + D[5]*J[39];
    H[23] = D[3]*J[6] + D[4]*J[23] + D[5]*J[40];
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
    H[3] = D[0]*J[3] + D[1]*J[20] + D[2]*J[37];
    H[4] = D[0]*J[4] + D[1]*J[21] + D[2]*J[38];
    H[5] = D[0]*J[5] + D[1]*J[22] + D[2]*J[39];
    H[6] = D[0]*J[6] + D[1]*J[23] + D[2]*J[40];
    H[7] = D[0]*J[7] + D[1]*J[24] + D[2]*J[41];
    H[8] = D[0]*J[8] + D[1]*J[25] + D[2]*J[42];
    H[17] = D[3];
    H[18] = D[4];
    H[19] = D[5];
    H[20] = D[3]*J[3] + D[4]*J[20] + D[5]*J[37];
    H[21] = D[3]*J[4] + D[4]*J[21] + D[5]*J[38];
    H[22] = D[3]*J[5] + D[4]*J[22] + D[5]*J[39];
    H[23] = D[3]*J[6] + D[4]*J[23] + D[5]*J[40];
    H[24] = D[3]*J[7] + D[4]*J[24] + D[5]*J[41];
    H[25] = D[3]*J[8] + D[4]*J[25] + D[5]*J[42];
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
    H[3] = D[0]*J[3] + D[1]*J[20] + D[2]*J[37];
    H[4] = D[0]*J[4] + D[1]*J[21] + D[2]*J[38];
    H[5] = D[0]*J[5] + D[1]*J[22] + D[2]*J[39];
    H[6] = D[0]*J[6] + D[1]*J[23] + D[2]*J[40];
    H[7] = D[0]*J[7] + D[1]*J[24] + D[2]*J[41];
    H[8] = D[0]*J[8] + D[1]*J[25] + D[2]*J[42];
    H[9] = D[0]*J[9] + D[1]*J[26] + D[2]*J[43];
    H[17] = D[3];
    H[18] = D[4];
    H[19] = D[5];
    H[20] = D[3]*J[3] + D[4]*J[20] + D[5]*J[37];
    H[21] = D[3]*J[4] + D[4]*J[21] + D[5]*J[38];
    H[22] = D[3]*J[5] + D[4]*J[22] + D[5]*J[39];
    H[23] = D[3]*J[6] + D[4]*J[23] + D[5]*J[40];
    H[24] = D[3]*J[7] + D[4]*J[24] + D[5]*J[41];
    H[25] = D[3]*J[8] + D[4]*J[25] + D[5]*J[42];
    H[26] = D[3]*J[9] + D[4]*J[26] + D[5]*J[43];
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
    H[10] = D[1]*J[27] + D[2]*J[44];
    H[11] = D[0]*J[11] + D[1]*J[28] + D[2]*J[45];
    H[17] = D[3];
    H[18] = D[4];
    H[19] = D[5];
    H[27] = D[4]*J[27] + D[5]*J[44];
    H[28] = D[3]*J[11] + D[4]*J[28] + D[5]*J[45];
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
    H[10] = D[0]*J[10] + D[1]*J[27] + D[2]*J[44];
    H[11] = D[0]*J[11] + D[1]*J[28] + D[2]*J[45];
    H[12] = D[0]*J[12] + D[1]*J[29] + D[2]*J[46];
    H[13] = D[0]*J[13] + D[1]*J[30] + D[2]*J[47];
    H[17] = D[3];
    H[18] = D[4];
    H[19] = D[5];
    H[27] = D[3]*J[10] + D[4]*J[27] + D[5]*J[44];
    H[28] = D[3]*J[11] + D[4]*J[28] + D[5]*J[45];
    H[29] = D[3]*J[12] + D[4]*J[29] + D[5]*J[46];
    H[30] = D[3]*J[13] + D[4]*J[30] + D[5]*J[47];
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
    H[10] = D[0]*J[10] + D[1]*J[27] + D[2]*J[44];
    H[11] = D[0]*J[11] + D[1]*J[28] + D[2]*J[45];
    H[12] = D[0]*J[12] + D[1]*J[29] + D[2]*J[46];
    H[13] = D[0]*J[13] + D[1]*J[30] + D[2]*J[47];
    H[14] = D[0]*J[14] + D[1]*J[31] + D[2]*J[48];
    H[15] = D[0]*J[15] + D[1]*J[32] + D[2]*J[49];
    H[17] = D[3];
    H[18] = D[4];
    H[19] = D[5];
    H[27] = D[3]*J[10] + D[4]*J[27] + D[5]*J[44];
    H[28] = D[3]*J[11] + D[4]*J[28] + D[5]*J[45];
    H[29] = D[3]*J[12] + D[4]*J[29] + D[5]*J[46];
    H[30] = D[3]*J[13] + D[4]*J[30] + D[5]*J[47];
    H[31] = D[3]*J[14] + D[4]*J[31] + D[5]*J[48];
    H[32] = D[3]*J[15] + D[4]*J[32] + D[5]*J[49];
    (void)D;
    (void)J;
}

/* 70 operations */
static void chain_m7(const double *restrict D, const double *restrict J, double *restrict H)
{
    memset(H, 0, 2 * NS * sizeof(double));
    H[0] = D[0];
    H[1] = D[1];
    H[2] = D[2];
    H[10] = D[0]*J[10] + D[1]*J[27] + D[2]*J[44];
    H[11] = D[0]*J[11] + D[1]*J[28] + D[2]*J[45];
    H[12] = D[0]*J[12] + D[1]*J[29] + D[2]*J[46];
    H[13] = D[0]*J[13] + D[1]*J[30] + D[2]*J[47];
    H[14] = D[0]*J[14] + D[1]*J[31] + D[2]*J[48];
    H[15] = D[0]*J[15] + D[1]*J[32] + D[2]*J[49];
    H[16] = D[0]*J[16] + D[1]*J[33] + D[2]*J[50];
    H[17] = D[3];
    H[18] = D[4];
    H[19] = D[5];
    H[27] = D[3]*J[10] + D[4]*J[27] + D[5]*J[44];
    H[28] = D[3]*J[11] + D[4]*J[28] + D[5]*J[45];
    H[29] = D[3]*J[12] + D[4]*J[29] + D[5]*J[46];
    H[30] = D[3]*J[13] + D[4]*J[30] + D[5]*J[47];
    H[31] = D[3]*J[14] + D[4]*J[31] + D[5]*J[48];
    H[32] = D[3]*J[15] + D[4]*J[32] + D[5]*J[49];
    H[33] = D[3]*J[16] + D[4]*J[33] + D[5]*J[50];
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

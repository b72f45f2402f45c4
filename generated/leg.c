/* Generated measurement model leg -- generated, do not edit.
 * Source: leg (sha256 4c4f1b27046c685a9e2a477fa01abd7c7545640c3c02784964fbbcb221125bbc)
 * Generator: gamodel codegen 0.2.0
 * Regenerate with: gamodel generate leg
 * Operation counts (C kernels, after cse): markers 163, markers_jacobian 786, params_jacobian 146, joints 163
 * Measurement (gam_measure_all, 1 / 2 / 3 cameras): 1536 / 2286 / 3036 operations
 * (markers_jacobian + 134 per projection with its Jacobian + the chain rule per marker).
 *
 * Layouts (row-major, per state): markers (N_MARKER, 3); markers_jacobian: positions (N_MARKER, 3)
 * then d/dq (N_MARKER, 3, N_STATE); params_jacobian (N_MARKER, 3, N_PARAM); joints (N_SEGMENT + 1, 3).
 * Cameras: packed rows fx, fy, cx, cy, k1, k2, p1, p2, k3, R (9, row-major), t (3).
 */
#include <math.h>
#include <string.h>

#define NS 11
#define NP 4
#define NM 4
#define NJ 15
#define N_MJ 144
#define N_PJ 48

static const char model_name[] = "leg";

/* 163 operations */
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
    const double t23 = t1 + t2 + t4;
    const double t24 = t13*t23 + t15;
    const double t25 = c7*s6;
    const double t26 = t21*t22 + t24*t25 - s7*t11;
    const double t27 = t12 - p[1]*t26;
    const double t28 = t14*t20 - c3*t18;
    const double t29 = t10 + t23*t9;
    const double t30 = t22*t28 + t25*t29 - s7*t16;
    const double t31 = t17 - p[1]*t30;
    const double t32 = (t0 + t5)*t8;
    const double t33 = s5*t20;
    const double t34 = t22*t32 + t25*t33 - s7*t18;
    const double t35 = t19 - p[1]*t34;
    const double t36 = s7*s8;
    const double t37 = c6*t36 - c8*s6;
    const double t38 = c7*s8;
    const double t39 = c6*c8 + s6*t36;
    const double t40 = t11*t38 + t21*t37 + t24*t39;
    const double t41 = c9*t26 + s9*t40;
    const double t42 = t27 - p[2]*t41;
    const double t43 = t16*t38 + t28*t37 + t29*t39;
    const double t44 = c9*t30 + s9*t43;
    const double t45 = t31 - p[2]*t44;
    const double t46 = t18*t38 + t32*t37 + t33*t39;
    const double t47 = c9*t34 + s9*t46;
    const double t48 = t35 - p[2]*t47;
    const double t49 = c9*t40 - s9*t26;
    const double t50 = 0.8799890002062457*p[3];
    const double t51 = 0.47499406261132576*p[3];
    const double t52 = c9*t43 - s9*t30;
    const double t53 = c9*t46 - s9*t34;
    out[0] = t12;
    out[1] = t17;
    out[2] = t19;
    out[3] = t27;
    out[4] = t31;
    out[5] = t35;
    out[6] = t42;
    out[7] = t45;
    out[8] = t48;
    out[9] = (c10*t49 - s10*t41)*t50 + t42 - (c10*t41 + s10*t49)*t51;
    out[10] = (c10*t52 - s10*t44)*t50 + t45 - (c10*t44 + s10*t52)*t51;
    out[11] = (c10*t53 - s10*t47)*t50 + t48 - (c10*t47 + s10*t53)*t51;
    (void)q;
    (void)p;
    (void)out;
}

/* 786 operations */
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
    const double t0 = s4*s4;
    const double t1 = c5*c5;
    const double t2 = t0*t1;
    const double t3 = -t2;
    const double t4 = s5*s5;
    const double t5 = c4*c5;
    const double t6 = 1.0 + t5;
    const double t7 = t6*t6;
    const double t8 = t7 - t4;
    const double t9 = t3 + t8;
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
    const double t30 = t2 + t8;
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
    const double t42 = c7*t41;
    const double t43 = s6*t42 + t28*t38 - t39;
    const double t44 = t23 - p[1]*t43;
    const double t45 = s7*t24;
    const double t46 = t3 + t4 + t7;
    const double t47 = t11*t46;
    const double t48 = c7*t24;
    const double t49 = s5*t10;
    const double t50 = t48*t49;
    const double t51 = s6*t50 + t28*t47 - t45;
    const double t52 = t25 - p[1]*t51;
    const double t53 = c9*t33;
    const double t54 = c6*s8;
    const double t55 = c8*s6;
    const double t56 = s7*t54 - t55;
    const double t57 = c7*t15;
    const double t58 = s6*s8;
    const double t59 = s7*t58;
    const double t60 = c6*c8;
    const double t61 = t59 + t60;
    const double t62 = s8*t57 + t27*t56 + t31*t61;
    const double t63 = s9*t62;
    const double t64 = t53 + t63;
    const double t65 = -p[2]*t64;
    const double t66 = t35 + t65;
    const double t67 = c9*t43;
    const double t68 = c7*t22;
    const double t69 = s8*t68 + t38*t56 + t41*t61;
    const double t70 = s9*t69;
    const double t71 = t67 + t70;
    const double t72 = t44 - p[2]*t71;
    const double t73 = c9*t51;
    const double t74 = t24*t49;
    const double t75 = s8*t48 + t47*t56 + t61*t74;
    const double t76 = s9*t75;
    const double t77 = t73 + t76;
    const double t78 = t52 - p[2]*t77;
    const double t79 = c9*t62 - s9*t33;
    const double t80 = c10*t79;
    const double t81 = t80 - s10*t64;
    const double t82 = 0.8799890002062457*p[3];
    const double t83 = c10*t64;
    const double t84 = s10*t79;
    const double t85 = 0.47499406261132576*p[3];
    const double t86 = t81*t82 - (t83 + t84)*t85;
    const double t87 = c9*t69 - s9*t43;
    const double t88 = c10*t87;
    const double t89 = t88 - s10*t71;
    const double t90 = c10*t71;
    const double t91 = s10*t87;
    const double t92 = c10*t77;
    const double t93 = c9*t75 - s9*t51;
    const double t94 = s10*t93;
    const double t95 = c10*t93;
    const double t96 = t95 - s10*t77;
    const double t97 = t20 - t19;
    const double t98 = p[0]*t97;
    const double t99 = 0.5*t9;
    const double t100 = 1.0/t7;
    const double t101 = t100*t24;
    const double t102 = s4*t1;
    const double t103 = 2.0*c4*t102;
    const double t104 = c5*t6;
    const double t105 = -2.0*s4*t104;
    const double t106 = (t105 - t103)*t11;
    const double t107 = t101*t99 + t106;
    const double t108 = p[0]*t107;
    const double t109 = -s3*t108;
    const double t110 = s5*t100;
    const double t111 = c4*t110;
    const double t112 = 2.0*s5;
    const double t113 = c5*t112;
    const double t114 = -t113;
    const double t115 = t0*t113;
    const double t116 = -c4*t112*t6;
    const double t117 = t115 + t116;
    const double t118 = (t114 + t117)*t11 + t111*t99;
    const double t119 = c4*t4;
    const double t120 = t10*t119;
    const double t121 = (t119 - t104)*t10;
    const double t122 = t121 - t120;
    const double t123 = c3*t122 - s3*t118;
    const double t124 = p[0]*t123;
    const double t125 = c3*t108;
    const double t126 = c3*t118 + s3*t122;
    const double t127 = p[0]*t126;
    const double t128 = t10*t2;
    const double t129 = (t2 - c4*t104)*t10;
    const double t130 = t128 - t129;
    const double t131 = p[0]*t130;
    const double t132 = s4*s5;
    const double t133 = t132*t5;
    const double t134 = t10*t133;
    const double t135 = (t132*t6 + t133)*t10;
    const double t136 = t134 - t135;
    const double t137 = p[0]*t136;
    const double t138 = t36 - t37;
    const double t139 = t14 - t40;
    const double t140 = t138*t28 + t139*t32 - s7*t97;
    const double t141 = t98 - p[1]*t140;
    const double t142 = s7*t107;
    const double t143 = t129 - t128;
    const double t144 = t110*t2 + t49*t5;
    const double t145 = c3*t144 - s3*t143;
    const double t146 = 0.5*t101;
    const double t147 = (t103 + t105)*t11 + t146*t30;
    const double t148 = t147*t32;
    const double t149 = c3*t148 + s3*t142 + t145*t28;
    const double t150 = t109 - p[1]*t149;
    const double t151 = t135 - t134;
    const double t152 = s4*t4;
    const double t153 = (t102 - t152)*t10 + t100*t152*t5;
    const double t154 = c3*t153 - s3*t151;
    const double t155 = t120 - t121;
    const double t156 = 0.5*t111;
    const double t157 = (t114 + t116 - t115)*t11 + t156*t30;
    const double t158 = c3*t157 - s3*t155;
    const double t159 = t154*t28 + t158*t32 - s7*t123;
    const double t160 = t124 - p[1]*t159;
    const double t161 = t28*t31 - t27*t32;
    const double t162 = -p[1]*t161;
    const double t163 = c6*s7;
    const double t164 = s6*s7;
    const double t165 = -t163*t27 - t164*t31 - t57;
    const double t166 = -p[1]*t165;
    const double t167 = t16 + t34;
    const double t168 = c3*t143 + s3*t144;
    const double t169 = s3*t148 + t168*t28 - c3*t142;
    const double t170 = t125 - p[1]*t169;
    const double t171 = c3*t151 + s3*t153;
    const double t172 = c3*t155 + s3*t157;
    const double t173 = t171*t28 + t172*t32 - s7*t126;
    const double t174 = t127 - p[1]*t173;
    const double t175 = c6*t42 - t32*t38;
    const double t176 = -p[1]*t175;
    const double t177 = -t163*t38 - t164*t41 - t68;
    const double t178 = -p[1]*t177;
    const double t179 = t106 + t146*t46;
    const double t180 = t144*t32 + t179*t28 - s7*t130;
    const double t181 = t131 - p[1]*t180;
    const double t182 = (t113 + t117)*t11 + t156*t46;
    const double t183 = t153*t32 + t182*t28 - s7*t136;
    const double t184 = t137 - p[1]*t183;
    const double t185 = c6*t50 - t32*t47;
    const double t186 = -p[1]*t185;
    const double t187 = -t163*t47 - t164*t74 - t48;
    const double t188 = -p[1]*t187;
    const double t189 = c7*s8;
    const double t190 = t138*t56 + t139*t61 + t189*t97;
    const double t191 = c9*t140 + s9*t190;
    const double t192 = t141 - p[2]*t191;
    const double t193 = t107*t189;
    const double t194 = t147*t61;
    const double t195 = c3*t194 + t145*t56 - s3*t193;
    const double t196 = c9*t149 + s9*t195;
    const double t197 = t150 - p[2]*t196;
    const double t198 = t123*t189 + t154*t56 + t158*t61;
    const double t199 = c9*t159 + s9*t198;
    const double t200 = t160 - p[2]*t199;
    const double t201 = -t59 - t60;
    const double t202 = t201*t27 + t31*t56;
    const double t203 = c9*t161 + s9*t202;
    const double t204 = t162 - p[2]*t203;
    const double t205 = c7*t54;
    const double t206 = c7*t31*t58 + t205*t27 - s8*t29;
    const double t207 = c9*t165 + s9*t206;
    const double t208 = t166 - p[2]*t207;
    const double t209 = s7*t60 + t58;
    const double t210 = s7*t55 - t54;
    const double t211 = c8*t57 + t209*t27 + t210*t31;
    const double t212 = p[2]*s9;
    const double t213 = -t211*t212;
    const double t214 = -p[2]*t79;
    const double t215 = t167 + t65;
    const double t216 = c3*t193 + s3*t194 + t168*t56;
    const double t217 = c9*t169 + s9*t216;
    const double t218 = t170 - p[2]*t217;
    const double t219 = t126*t189 + t171*t56 + t172*t61;
    const double t220 = c9*t173 + s9*t219;
    const double t221 = t174 - p[2]*t220;
    const double t222 = t201*t38 + t41*t56;
    const double t223 = c9*t175 + s9*t222;
    const double t224 = t176 - p[2]*t223;
    const double t225 = t205*t38 + t42*t58 - s8*t39;
    const double t226 = c9*t177 + s9*t225;
    const double t227 = t178 - p[2]*t226;
    const double t228 = c8*t68 + t209*t38 + t210*t41;
    const double t229 = -t212*t228;
    const double t230 = -p[2]*t87;
    const double t231 = t130*t189 + t144*t61 + t179*t56;
    const double t232 = c9*t180 + s9*t231;
    const double t233 = t181 - p[2]*t232;
    const double t234 = t136*t189 + t153*t61 + t182*t56;
    const double t235 = c9*t183 + s9*t234;
    const double t236 = t184 - p[2]*t235;
    const double t237 = t201*t47 + t56*t74;
    const double t238 = c9*t185 + s9*t237;
    const double t239 = t186 - p[2]*t238;
    const double t240 = t205*t47 + t50*t58 - s8*t45;
    const double t241 = c9*t187 + s9*t240;
    const double t242 = t188 - p[2]*t241;
    const double t243 = c8*t48 + t209*t47 + t210*t74;
    const double t244 = s9*t243;
    const double t245 = -p[2]*t244;
    const double t246 = -p[2]*t93;
    const double t247 = c9*t190 - s9*t140;
    const double t248 = c9*t195 - s9*t149;
    const double t249 = c9*t198 - s9*t159;
    const double t250 = c9*t202 - s9*t161;
    const double t251 = c9*t206 - s9*t165;
    const double t252 = c10*t211;
    const double t253 = s10*t211;
    const double t254 = -t53 - t63;
    const double t255 = -t84;
    const double t256 = c9*t216 - s9*t169;
    const double t257 = c9*t219 - s9*t173;
    const double t258 = c9*t222 - s9*t175;
    const double t259 = c9*t225 - s9*t177;
    const double t260 = s9*t228;
    const double t261 = c9*t228;
    const double t262 = -t67 - t70;
    const double t263 = -t91;
    const double t264 = c9*t231 - s9*t180;
    const double t265 = c9*t234 - s9*t183;
    const double t266 = c9*t237 - s9*t185;
    const double t267 = c9*t240 - s9*t187;
    const double t268 = c9*t243;
    const double t269 = -t73 - t76;
    const double t270 = -t94;
    out[0] = t17;
    out[1] = t23;
    out[2] = t25;
    out[3] = t35;
    out[4] = t44;
    out[5] = t52;
    out[6] = t66;
    out[7] = t72;
    out[8] = t78;
    out[9] = t66 + t86;
    out[10] = t72 + t82*t89 - (t90 + t91)*t85;
    out[11] = t78 + t82*t96 - (t92 + t94)*t85;
    out[12] = 1.0;
    out[15] = t98;
    out[16] = t109;
    out[17] = t124;
    out[24] = 1.0;
    out[26] = t16;
    out[27] = t125;
    out[28] = t127;
    out[36] = 1.0;
    out[38] = t131;
    out[39] = t137;
    out[45] = 1.0;
    out[48] = t141;
    out[49] = t150;
    out[50] = t160;
    out[51] = t162;
    out[52] = t166;
    out[57] = 1.0;
    out[59] = t167;
    out[60] = t170;
    out[61] = t174;
    out[62] = t176;
    out[63] = t178;
    out[69] = 1.0;
    out[71] = t181;
    out[72] = t184;
    out[73] = t186;
    out[74] = t188;
    out[78] = 1.0;
    out[81] = t192;
    out[82] = t197;
    out[83] = t200;
    out[84] = t204;
    out[85] = t208;
    out[86] = t213;
    out[87] = t214;
    out[90] = 1.0;
    out[92] = t215;
    out[93] = t218;
    out[94] = t221;
    out[95] = t224;
    out[96] = t227;
    out[97] = t229;
    out[98] = t230;
    out[102] = 1.0;
    out[104] = t233;
    out[105] = t236;
    out[106] = t239;
    out[107] = t242;
    out[108] = t245;
    out[109] = t246;
    out[111] = 1.0;
    out[114] = (c10*t247 - s10*t191)*t82 + t192 - (c10*t191 + s10*t247)*t85;
    out[115] = (c10*t248 - s10*t196)*t82 + t197 - (c10*t196 + s10*t248)*t85;
    out[116] = (c10*t249 - s10*t199)*t82 + t200 - (c10*t199 + s10*t249)*t85;
    out[117] = (c10*t250 - s10*t203)*t82 + t204 - (c10*t203 + s10*t250)*t85;
    out[118] = (c10*t251 - s10*t207)*t82 + t208 - (c10*t207 + s10*t251)*t85;
    out[119] = (c9*t252 - s9*t253)*t82 + t213 - (c9*t253 + s9*t252)*t85;
    out[120] = (c10*t254 + t255)*t82 + t214 - (s10*t254 + t80)*t85;
    out[121] = (t255 - t83)*t82 - t81*t85;
    out[123] = 1.0;
    out[125] = t215 + t86;
    out[126] = (c10*t256 - s10*t217)*t82 + t218 - (c10*t217 + s10*t256)*t85;
    out[127] = (c10*t257 - s10*t220)*t82 + t221 - (c10*t220 + s10*t257)*t85;
    out[128] = (c10*t258 - s10*t223)*t82 + t224 - (c10*t223 + s10*t258)*t85;
    out[129] = (c10*t259 - s10*t226)*t82 + t227 - (c10*t226 + s10*t259)*t85;
    out[130] = (c10*t261 - s10*t260)*t82 + t229 - (c10*t260 + s10*t261)*t85;
    out[131] = (c10*t262 + t263)*t82 + t230 - (s10*t262 + t88)*t85;
    out[132] = (t263 - t90)*t82 - t85*t89;
    out[135] = 1.0;
    out[137] = (c10*t264 - s10*t232)*t82 + t233 - (c10*t232 + s10*t264)*t85;
    out[138] = (c10*t265 - s10*t235)*t82 + t236 - (c10*t235 + s10*t265)*t85;
    out[139] = (c10*t266 - s10*t238)*t82 + t239 - (c10*t238 + s10*t266)*t85;
    out[140] = (c10*t267 - s10*t241)*t82 + t242 - (c10*t241 + s10*t267)*t85;
    out[141] = (c10*t268 - s10*t244)*t82 + t245 - (c10*t244 + s10*t268)*t85;
    out[142] = (c10*t269 + t270)*t82 + t246 - (s10*t269 + t95)*t85;
    out[143] = (t270 - t92)*t82 - t85*t96;
    (void)q;
    (void)p;
    (void)out;
}

/* 146 operations */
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
    const double t12 = c3*t8;
    const double t13 = s3*s5;
    const double t14 = -t13;
    const double t15 = t12*t6 + t14;
    const double t16 = c5*s4;
    const double t17 = t16*t7;
    const double t18 = s3*t16 + t10*t17;
    const double t19 = c6*c7;
    const double t20 = t0 + t5;
    const double t21 = t12*t20 + t14;
    const double t22 = c7*s6;
    const double t23 = t18*t19 + t21*t22 - s7*t11;
    const double t24 = -t23;
    const double t25 = t13*t17 - c3*t16;
    const double t26 = t10 + t20*t9;
    const double t27 = t19*t25 + t22*t26 - s7*t15;
    const double t28 = -t27;
    const double t29 = (t1 + t2 + t4)*t8;
    const double t30 = s5*t17;
    const double t31 = t19*t29 + t22*t30 - s7*t16;
    const double t32 = -t31;
    const double t33 = s7*s8;
    const double t34 = c6*t33 - c8*s6;
    const double t35 = c7*s8;
    const double t36 = c6*c8 + s6*t33;
    const double t37 = t11*t35 + t18*t34 + t21*t36;
    const double t38 = c9*t23 + s9*t37;
    const double t39 = -t38;
    const double t40 = t15*t35 + t25*t34 + t26*t36;
    const double t41 = c9*t27 + s9*t40;
    const double t42 = -t41;
    const double t43 = t16*t35 + t29*t34 + t30*t36;
    const double t44 = c9*t31 + s9*t43;
    const double t45 = -t44;
    const double t46 = c9*t37 - s9*t23;
    const double t47 = c9*t40 - s9*t27;
    const double t48 = c9*t43 - s9*t31;
    out[0] = t11;
    out[4] = t15;
    out[8] = t16;
    out[12] = t11;
    out[13] = t24;
    out[16] = t15;
    out[17] = t28;
    out[20] = t16;
    out[21] = t32;
    out[24] = t11;
    out[25] = t24;
    out[26] = t39;
    out[28] = t15;
    out[29] = t28;
    out[30] = t42;
    out[32] = t16;
    out[33] = t32;
    out[34] = t45;
    out[36] = t11;
    out[37] = t24;
    out[38] = t39;
    out[39] = 0.8799890002062457*(c10*t46 - s10*t38) - 0.47499406261132576*(c10*t38 + s10*t46);
    out[40] = t15;
    out[41] = t28;
    out[42] = t42;
    out[43] = 0.8799890002062457*(c10*t47 - s10*t41) - 0.47499406261132576*(c10*t41 + s10*t47);
    out[44] = t16;
    out[45] = t32;
    out[46] = t45;
    out[47] = 0.8799890002062457*(c10*t48 - s10*t44) - 0.47499406261132576*(c10*t44 + s10*t48);
    (void)q;
    (void)p;
    (void)out;
}

/* 163 operations */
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
    const double t23 = t1 + t2 + t4;
    const double t24 = t13*t23 + t15;
    const double t25 = c7*s6;
    const double t26 = t21*t22 + t24*t25 - s7*t11;
    const double t27 = t12 - p[1]*t26;
    const double t28 = t14*t20 - c3*t18;
    const double t29 = t10 + t23*t9;
    const double t30 = t22*t28 + t25*t29 - s7*t16;
    const double t31 = t17 - p[1]*t30;
    const double t32 = (t0 + t5)*t8;
    const double t33 = s5*t20;
    const double t34 = t22*t32 + t25*t33 - s7*t18;
    const double t35 = t19 - p[1]*t34;
    const double t36 = s7*s8;
    const double t37 = c6*t36 - c8*s6;
    const double t38 = c7*s8;
    const double t39 = c6*c8 + s6*t36;
    const double t40 = t11*t38 + t21*t37 + t24*t39;
    const double t41 = c9*t26 + s9*t40;
    const double t42 = t27 - p[2]*t41;
    const double t43 = t16*t38 + t28*t37 + t29*t39;
    const double t44 = c9*t30 + s9*t43;
    const double t45 = t31 - p[2]*t44;
    const double t46 = t18*t38 + t32*t37 + t33*t39;
    const double t47 = c9*t34 + s9*t46;
    const double t48 = t35 - p[2]*t47;
    const double t49 = c9*t40 - s9*t26;
    const double t50 = 0.8799890002062457*p[3];
    const double t51 = 0.47499406261132576*p[3];
    const double t52 = c9*t43 - s9*t30;
    const double t53 = c9*t46 - s9*t34;
    out[0] = q[0];
    out[1] = q[1];
    out[2] = q[2];
    out[3] = t12;
    out[4] = t17;
    out[5] = t19;
    out[6] = t27;
    out[7] = t31;
    out[8] = t35;
    out[9] = t42;
    out[10] = t45;
    out[11] = t48;
    out[12] = (c10*t49 - s10*t41)*t50 + t42 - (c10*t41 + s10*t49)*t51;
    out[13] = (c10*t52 - s10*t44)*t50 + t45 - (c10*t44 + s10*t52)*t51;
    out[14] = (c10*t53 - s10*t47)*t50 + t48 - (c10*t47 + s10*t53)*t51;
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
/* 26 operations */
static void chain_m0(const double *restrict D, const double *restrict J, double *restrict H)
{
    memset(H, 0, 2 * NS * sizeof(double));
    H[0] = D[0];
    H[1] = D[1];
    H[2] = D[2];
    H[3] = D[0]*J[3] + D[1]*J[14];
    H[4] = D[0]*J[4] + D[1]*J[15] + D[2]*J[26];
    H[5] = D[0]*J[5] + D[1]*J[16] + D[2]*J[27];
    H[11] = D[3];
    H[12] = D[4];
    H[13] = D[5];
    H[14] = D[3]*J[3] + D[4]*J[14];
    H[15] = D[3]*J[4] + D[4]*J[15] + D[5]*J[26];
    H[16] = D[3]*J[5] + D[4]*J[16] + D[5]*J[27];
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
    H[3] = D[0]*J[3] + D[1]*J[14];
    H[4] = D[0]*J[4] + D[1]*J[15] + D[2]*J[26];
    H[5] = D[0]*J[5] + D[1]*J[16] + D[2]*J[27];
    H[6] = D[0]*J[6] + D[1]*J[17] + D[2]*J[28];
    H[7] = D[0]*J[7] + D[1]*J[18] + D[2]*J[29];
    H[11] = D[3];
    H[12] = D[4];
    H[13] = D[5];
    H[14] = D[3]*J[3] + D[4]*J[14];
    H[15] = D[3]*J[4] + D[4]*J[15] + D[5]*J[26];
    H[16] = D[3]*J[5] + D[4]*J[16] + D[5]*J[27];
    H[17] = D[3]*J[6] + D[4]*J[17] + D[5]*J[28];
    H[18] = D[3]*J[7] + D[4]*J[18] + D[5]*J[29];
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
    H[3] = D[0]*J[3] + D[1]*J[14];
    H[4] = D[0]*J[4] + D[1]*J[15] + D[2]*J[26];
    H[5] = D[0]*J[5] + D[1]*J[16] + D[2]*J[27];
    H[6] = D[0]*J[6] + D[1]*J[17] + D[2]*J[28];
    H[7] = D[0]*J[7] + D[1]*J[18] + D[2]*J[29];
    H[8] = D[0]*J[8] + D[1]*J[19] + D[2]*J[30];
    H[9] = D[0]*J[9] + D[1]*J[20] + D[2]*J[31];
    H[11] = D[3];
    H[12] = D[4];
    H[13] = D[5];
    H[14] = D[3]*J[3] + D[4]*J[14];
    H[15] = D[3]*J[4] + D[4]*J[15] + D[5]*J[26];
    H[16] = D[3]*J[5] + D[4]*J[16] + D[5]*J[27];
    H[17] = D[3]*J[6] + D[4]*J[17] + D[5]*J[28];
    H[18] = D[3]*J[7] + D[4]*J[18] + D[5]*J[29];
    H[19] = D[3]*J[8] + D[4]*J[19] + D[5]*J[30];
    H[20] = D[3]*J[9] + D[4]*J[20] + D[5]*J[31];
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
    H[3] = D[0]*J[3] + D[1]*J[14];
    H[4] = D[0]*J[4] + D[1]*J[15] + D[2]*J[26];
    H[5] = D[0]*J[5] + D[1]*J[16] + D[2]*J[27];
    H[6] = D[0]*J[6] + D[1]*J[17] + D[2]*J[28];
    H[7] = D[0]*J[7] + D[1]*J[18] + D[2]*J[29];
    H[8] = D[0]*J[8] + D[1]*J[19] + D[2]*J[30];
    H[9] = D[0]*J[9] + D[1]*J[20] + D[2]*J[31];
    H[10] = D[0]*J[10] + D[1]*J[21] + D[2]*J[32];
    H[11] = D[3];
    H[12] = D[4];
    H[13] = D[5];
    H[14] = D[3]*J[3] + D[4]*J[14];
    H[15] = D[3]*J[4] + D[4]*J[15] + D[5]*J[26];
    H[16] = D[3]*J[5] + D[4]*J[16] + D[5]*J[27];
    H[17] = D[3]*J[6] + D[4]*J[17] + D[5]*J[28];
    H[18] = D[3]*J[7] + D[4]*J[18] + D[5]*J[29];
    H[19] = D[3]*J[8] + D[4]*J[19] + D[5]*J[30];
    H[20] = D[3]*J[9] + D[4]*J[20] + D[5]*J[31];
    H[21] = D[3]*J[10] + D[4]*J[21] + D[5]*J[32];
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

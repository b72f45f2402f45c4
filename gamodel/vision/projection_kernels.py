# Camera projection kernels -- generated, do not edit.
# Source: codegen.projection (sha256 cc662f81ef8a2fa1f65c22cc49d2f193084d86f4214dea675218216d8e4f4ef1 of its file)
# Generator: gamodel codegen 0.2.0
# Regenerate with: gamodel generate
# Operation counts (Python kernels, after cse): project 53, project_jacobian 134
"""OpenCV pinhole + radial-tangential projection and its Jacobian, printed from codegen.projection.

Generated, not written, so that the Python and the C (which prints the same kernels) cannot differ.
gamodel.vision.projection runs these on numpy arrays (the same text runs on floats). X: the three
world coordinates (floats or arrays of one shape); cam: a packed camera row (21 floats); out
receives u, v pixels and, for project_jacobian, d(u, v)/dX row-major (2, 3).
"""

SOURCE_SHA256 = 'cc662f81ef8a2fa1f65c22cc49d2f193084d86f4214dea675218216d8e4f4ef1'
GENERATOR_VERSION = "0.2.0"
N_PACKED = 21
OP_COUNTS = { "project": 53, "project_jacobian": 134, }


def project(X, cam, out):  # 53 operations
    t0 = X[0]*cam[15] + X[1]*cam[16] + X[2]*cam[17] + cam[20]
    t1 = 1.0/(t0*t0)
    t2 = X[0]*cam[12] + X[1]*cam[13] + X[2]*cam[14] + cam[19]
    t3 = t1*t2*t2
    t4 = X[0]*cam[9] + X[1]*cam[10] + X[2]*cam[11] + cam[18]
    t5 = t1*t4*t4
    t6 = 2.0*t1*t2*t4
    t7 = t3 + t5
    t8 = (((cam[5] + cam[8]*t7)*t7 + cam[4])*t7 + 1.0)/t0
    out[0] = ((3.0*t5 + t3)*cam[7] + cam[6]*t6 + t4*t8)*cam[0] + cam[2]
    out[1] = ((3.0*t3 + t5)*cam[6] + cam[7]*t6 + t2*t8)*cam[1] + cam[3]


def project_jacobian(X, cam, out):  # 134 operations
    t0 = X[0]*cam[15] + X[1]*cam[16] + X[2]*cam[17] + cam[20]
    t1 = 1.0/(t0*t0)
    t2 = X[0]*cam[12] + X[1]*cam[13] + X[2]*cam[14] + cam[19]
    t3 = t1*t2*t2
    t4 = X[0]*cam[9] + X[1]*cam[10] + X[2]*cam[11] + cam[18]
    t5 = t1*t4*t4
    t6 = cam[6]*t2
    t7 = t1*t4
    t8 = 2.0*t7
    t9 = 1.0/t0
    t10 = t3 + t5
    t11 = cam[8]*t10
    t12 = cam[5] + t11
    t13 = cam[4] + t10*t12
    t14 = 1.0 + t10*t13
    t15 = t14*t9
    t16 = t1*t2
    t17 = cam[12]*t9 - cam[15]*t16
    t18 = 2.0*t9
    t19 = t18*t2
    t20 = ((t11*t19 + t12*t19)*t10 + t13*t19)*t9
    t21 = t18*t4
    t22 = cam[6]*t21 + cam[7]*t19
    t23 = (t20*t4 + t22)*cam[0]
    t24 = cam[9]*t9 - cam[15]*t7
    t25 = 6.0*t9
    t26 = ((t11*t21 + t12*t21)*t10 + t13*t21)*t9
    t27 = (cam[6]*t19 + cam[7]*t25*t4 + t14 + t26*t4)*cam[0]
    t28 = cam[13]*t9 - cam[16]*t16
    t29 = cam[10]*t9 - cam[16]*t7
    t30 = cam[14]*t9 - cam[17]*t16
    t31 = cam[11]*t9 - cam[17]*t7
    t32 = (cam[7]*t21 + t14 + t2*t20 + t25*t6)*cam[1]
    t33 = (t2*t26 + t22)*cam[1]
    out[0] = ((3.0*t5 + t3)*cam[7] + t15*t4 + t6*t8)*cam[0] + cam[2]
    out[1] = ((3.0*t3 + t5)*cam[6] + cam[7]*t2*t8 + t15*t2)*cam[1] + cam[3]
    out[2] = t17*t23 + t24*t27
    out[3] = t23*t28 + t27*t29
    out[4] = t23*t30 + t27*t31
    out[5] = t17*t32 + t24*t33
    out[6] = t28*t32 + t29*t33
    out[7] = t30*t32 + t31*t33

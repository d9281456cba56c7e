MODULE BGTask
    ! The world-zone example of the lecture notes (section 9.13.4).
    VAR wzstationary service;
    ! In a real cell the signal comes from the I/O configuration.
    VAR signaldo dolnHome1;
    CONST robtarget pHome1:=[[374.00,0.00,630.00],[0.707107,2.28879E-15,0.707107,1.6149E-15],[0,0,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];

    PROC startup()
        VAR shapedata volume;
        WZSphDef \Inside, volume, pHome1.trans, 50;
        WZDOSet \Stat, service \Inside, volume, dolnHome1, 1;
    ENDPROC
ENDMODULE

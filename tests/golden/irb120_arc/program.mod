MODULE MotionArc
    ! Circular moves: a full circle in two MoveC halves with a fly-by point in between, then a
    ! quarter arc with reorientation relative to the path, between lines.
    CONST robtarget pStart := [[400, -80, 250], [0, 0, 1, 0], [-1, 0, -1, 0], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];
    CONST robtarget pCir1 := [[320, 0, 250], [0, 0, 1, 0], [0, 0, 0, 0], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];
    CONST robtarget pMid := [[400, 80, 250], [0, 0, 1, 0], [0, 0, 0, 0], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];
    CONST robtarget pCir2 := [[480, 0, 250], [0, 0, 1, 0], [0, 0, 0, 0], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];
    CONST robtarget pTilt := [[350, 0, 350], [0, 0.1305262, 0.9914449, 0], [0, 0, 0, 0], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];
    CONST jointtarget jHome := [[0, 0, 0, 0, 90, 0], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];

    PROC main()
        ConfL \Off;
        MoveAbsJ jHome, v1000, fine, tool0;
        MoveJ pStart, v1000, fine, tool0;
        MoveC pCir1, pMid, v200, z10, tool0;
        MoveC pCir2, pStart, v200, fine, tool0;
        MoveL Offs(pStart, 0, 0, 50), v300, z20, tool0;
        MoveC Offs(pCir1, 0, 0, 80), pTilt, v150, z5, tool0;
        MoveL Offs(pTilt, 0, 0, -60), v200, fine, tool0;
        MoveAbsJ jHome, v1000, fine, tool0;
    ENDPROC
ENDMODULE

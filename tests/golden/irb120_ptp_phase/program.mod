MODULE GoldenPtp
    ! Joint moves with the fully synchronous PTP variant (selected in case.toml).
    CONST jointtarget j1 := [[30, 20, -10, 40, 60, 90], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];
    CONST jointtarget j2 := [[-40, -10, 30, -60, 90, -120], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];
    CONST jointtarget j3 := [[0, 0, 0, 0, 30, 0], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];

    PROC main()
        MoveAbsJ j1, v1000, fine, tool0;
        MoveAbsJ j2, v1000, z20, tool0;
        MoveAbsJ j3, v500, fine, tool0;
    ENDPROC
ENDMODULE

MODULE MotionMoveZero
    ! The lecture notes' MoveZero (section 9.13.6): time a MoveAbsJ to the zero position with a clock.
    ! The robot first moves away from zero so there is something to measure.
    CONST jointtarget jzero := [[0, 0, 0, 0, 0, 0], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];
    CONST jointtarget jAway := [[60, -30, 40, 90, -60, 180], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];
    VAR clock timer1;

    PROC main()
        MoveAbsJ jAway, v1000, fine, tool0;
        MoveZero;
    ENDPROC

    PROC MoveZero()
        VAR num diffTime;
        ClkReset timer1;
        ClkStart timer1;
        MoveAbsJ jzero, vmax, fine, tool0;
        ClkStop timer1;
        diffTime := ClkRead(timer1);
        TPWrite "Gemessene Zeit: " + NumToStr(diffTime, 2) + "s";
    ENDPROC
ENDMODULE

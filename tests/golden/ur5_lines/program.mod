MODULE GoldenUr5
    ! Lines on the UR5 (numerical inverse kinematics), with fly-by points.
    CONST robtarget p1 := [[-400, -150, 400], [0, 0, 1, 0], [0, 0, 0, 0], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];
    CONST robtarget p2 := [[-400, 150, 400], [0, 0, 1, 0], [0, 0, 0, 0], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];
    CONST robtarget p3 := [[-300, 150, 300], [0, 0, 1, 0], [0, 0, 0, 0], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];

    PROC main()
        MoveJ p1, v500, fine, tool0;
        MoveL p2, v200, z20, tool0;
        MoveL p3, v200, z10, tool0;
        MoveL p1, v200, fine, tool0;
    ENDPROC
ENDMODULE

MODULE GoldenZones
    ! Lines and joint moves through fly-by points of growing zones, every pair of move types.
    CONST robtarget p1 := [[300, -120, 300], [0, 0, 1, 0], [-1, 0, -1, 0], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];
    CONST robtarget p2 := [[460, -120, 300], [0, 0, 1, 0], [-1, 0, -1, 0], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];
    CONST robtarget p3 := [[460, 120, 300], [0, 0, 1, 0], [0, 0, 0, 0], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];
    CONST robtarget p4 := [[300, 120, 300], [0, 0, 1, 0], [0, 0, 0, 0], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];
    CONST robtarget pc := [[380, 0, 400], [0, 0, 1, 0], [0, 0, 0, 0], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];

    PROC main()
        ConfL \Off;
        ConfJ \Off;
        MoveJ p1, v1000, fine, tool0;
        MoveL p2, v500, z1, tool0;
        MoveL p3, v500, z10, tool0;
        MoveJ p4, v800, z50, tool0;
        MoveC pc, p2, v300, z20, tool0;
        MoveL p1, v500, z5, tool0;
        MoveJ p3, v1000, z30, tool0;
        MoveL p1, v400, fine, tool0;
    ENDPROC
ENDMODULE

MODULE MotionZones
    ! The same square path with zones z1 ... z50: larger zones cut the corners more and save time.
    ! The time of each lap is measured with a clock and written to the TP.
    CONST robtarget p1 := [[300, -120, 300], [0, 0, 1, 0], [-1, 0, -1, 0], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];
    CONST robtarget p2 := [[460, -120, 300], [0, 0, 1, 0], [-1, 0, -1, 0], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];
    CONST robtarget p3 := [[460, 120, 300], [0, 0, 1, 0], [0, 0, 0, 0], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];
    CONST robtarget p4 := [[300, 120, 300], [0, 0, 1, 0], [0, 0, 0, 0], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];
    VAR clock lap;

    PROC main()
        ConfL \Off;
        MoveJ p1, v1000, fine, tool0;
        Square z1;
        Square z5;
        Square z10;
        Square z20;
        Square z30;
        Square z40;
        Square z50;
    ENDPROC

    PROC Square(zonedata zone)
        ClkReset lap;
        ClkStart lap;
        MoveL p2, v500, zone, tool0;
        MoveL p3, v500, zone, tool0;
        MoveL p4, v500, zone, tool0;
        MoveL p1, v500, fine, tool0;
        ClkStop lap;
        TPWrite "Lap with zone " + NumToStr(zone.pzone_tcp, 0) + " mm: " + NumToStr(ClkRead(lap), 3) + " s";
    ENDPROC
ENDMODULE

MODULE MotionPalletising
    ! A 2 x 3 pallet in two layers on the IRB 120: FOR loops compute each place position with Offs,
    ! every second box is turned by 90 degrees with RelTool; pick from a fixed infeed position.
    PERS tooldata tSuction := [TRUE, [[0, 0, 80], [1, 0, 0, 0]], [0.3, [0, 0, 40], [1, 0, 0, 0], 0, 0, 0]];
    TASK PERS wobjdata wPallet := [FALSE, TRUE, "", [[300, 0, 100], [1, 0, 0, 0]], [[0, 0, 0], [1, 0, 0, 0]]];
    CONST robtarget pInfeed := [[300, -250, 150], [0, 0, 1, 0], [-1, 0, -1, 0], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];
    CONST robtarget pCorner := [[0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 0], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];
    CONST num pitch_x_mm := 60;
    CONST num pitch_y_mm := 80;
    CONST num height_mm := 40;
    VAR num nPlaced := 0;

    PROC main()
        VAR robtarget pBox;
        ConfL \Off;
        FOR layer FROM 0 TO 1 DO
            FOR row FROM 0 TO 1 DO
                FOR col FROM 0 TO 2 DO
                    pBox := Offs(pCorner, col * pitch_x_mm, row * pitch_y_mm, (layer + 1) * height_mm);
                    IF (row + col) MOD 2 = 1 THEN
                        pBox := RelTool(pBox, 0, 0, 0 \Rz:=90);
                    ENDIF
                    PickBox;
                    PlaceBox pBox;
                ENDFOR
            ENDFOR
        ENDFOR
        TPWrite "Pallet full: " + NumToStr(nPlaced, 0) + " boxes";
    ENDPROC

    PROC PickBox()
        MoveJ Offs(pInfeed, 0, 0, 60), v1500, z30, tSuction;
        MoveL pInfeed, v400, fine, tSuction;
        SetDO do2, 1;
        WaitTime 0.1;
        MoveL Offs(pInfeed, 0, 0, 60), v800, z20, tSuction;
    ENDPROC

    PROC PlaceBox(robtarget target)
        MoveJ Offs(target, 0, 0, 80), v1500, z30, tSuction \WObj:=wPallet;
        MoveL target, v300, fine, tSuction \WObj:=wPallet;
        SetDO do2, 0;
        WaitTime 0.1;
        Incr nPlaced;
        MoveL Offs(target, 0, 0, 80), v800, z20, tSuction \WObj:=wPallet;
    ENDPROC
ENDMODULE

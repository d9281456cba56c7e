MODULE Palletizing
    ! Places boxes on a pallet in a 3 x 4 pattern, two layers, turning every second box by 90 degrees.
    RECORD palletpattern
        num rows;
        num cols;
        num layers;
        num pitch_x_mm;
        num pitch_y_mm;
        num height_mm;
    ENDRECORD

    ALIAS num layercount;

    PERS tooldata tVacuum := [TRUE, [[0, 0, 100], [1, 0, 0, 0]], [2.5, [0, 0, 80], [1, 0, 0, 0], 0, 0, 0]];
    TASK PERS wobjdata wPallet := [FALSE, TRUE, "", [[250, -80, 50], [1, 0, 0, 0]], [[0, 0, 0], [1, 0, 0, 0]]];
    CONST robtarget pInfeed := [[0, -350, 100], [0, 0, 1, 0], [-1, 0, 0, 0], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];
    CONST robtarget pCorner := [[0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 0], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];
    CONST palletpattern pattern := [3, 4, 2, 60, 50, 40];
    VAR layercount nLayer := 0;
    LOCAL VAR num nPlaced := 0;

    PROC main()
        VAR robtarget pBox;
        nPlaced := 0;
        FOR layer FROM 0 TO pattern.layers - 1 DO
            nLayer := layer;
            FOR row FROM 0 TO pattern.rows - 1 DO
                FOR col FROM 0 TO pattern.cols - 1 DO
                    pBox := BoxTarget(row, col, layer);
                    PickBox;
                    PlaceBox pBox;
                ENDFOR
            ENDFOR
        ENDFOR
        TPWrite "Pallet full: " + NumToStr(nPlaced, 0) + " boxes";
    ENDPROC

    FUNC robtarget BoxTarget(num row, num col, num layer)
        VAR robtarget p;
        p := Offs(pCorner, col * pattern.pitch_x_mm, row * pattern.pitch_y_mm, (layer + 1) * pattern.height_mm);
        IF (row + col) MOD 2 = 1 THEN
            p := RelTool(p, 0, 0, 0 \Rz:=90);
        ENDIF
        RETURN p;
    ENDFUNC

    PROC PickBox()
        WaitDI diBoxReady, 1;
        MoveJ Offs(pInfeed, 0, 0, 200), v2000, z100, tVacuum;
        MoveL pInfeed, v500, fine, tVacuum;
        SetDO doVacuum, 1;
        WaitTime 0.2;
        MoveL Offs(pInfeed, 0, 0, 200), v1000, z50, tVacuum;
    ENDPROC

    PROC PlaceBox(robtarget target)
        MoveJ Offs(target, 0, 0, 250), v2000, z100, tVacuum \WObj:=wPallet;
        MoveL Offs(target, 0, 0, 20), v800, z5, tVacuum \WObj:=wPallet;
        MoveL target, v100, fine, tVacuum \WObj:=wPallet;
        SetDO doVacuum, 0;
        WaitTime 0.15;
        MoveL Offs(target, 0, 0, 250), v1500, z50, tVacuum \WObj:=wPallet;
        nPlaced := nPlaced + 1;
    ENDPROC
ENDMODULE

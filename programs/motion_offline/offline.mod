MODULE MOD_Offline
    ! A program in the style offline-programming tools generate: inline targets in every move,
    ! ConfJ\Off and ConfL\Off, one tool and one work object, a short fly-by zone, a final home move.
    PERS tooldata tPen := [TRUE,[[0,0,120],[1,0,0,0]],[0.2,[0,0,60],[1,0,0,0],0,0,0]];
    PERS wobjdata wSheet := [FALSE,TRUE,"",[[330,-100,120],[1,0,0,0]],[[0,0,0],[1,0,0,0]]];

    PROC main()
        ConfJ \Off;
        ConfL \Off;
        MoveAbsJ [[0,0,0,0,90,0],[9E9,9E9,9E9,9E9,9E9,9E9]],v1000,fine,tPen\WObj:=wSheet;
        MoveJ [[0,0,40],[0,0,1,0],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]],v1000,z5,tPen\WObj:=wSheet;
        MoveL [[0,0,0],[0,0,1,0],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]],v100,fine,tPen\WObj:=wSheet;
        MoveL [[100,0,0],[0,0,1,0],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]],v200,z1,tPen\WObj:=wSheet;
        MoveL [[100,100,0],[0,0,1,0],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]],v200,z1,tPen\WObj:=wSheet;
        MoveL [[50,150,0],[0,0,1,0],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]],v200,z1,tPen\WObj:=wSheet;
        MoveL [[0,100,0],[0,0,1,0],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]],v200,z1,tPen\WObj:=wSheet;
        MoveL [[0,0,0],[0,0,1,0],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]],v200,fine,tPen\WObj:=wSheet;
        MoveL [[0,0,40],[0,0,1,0],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]],v500,z5,tPen\WObj:=wSheet;
        MoveAbsJ [[0,0,0,0,90,0],[9E9,9E9,9E9,9E9,9E9,9E9]],v1000,fine,tPen\WObj:=wSheet;
    ENDPROC
ENDMODULE

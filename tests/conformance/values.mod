MODULE ValuesArea
    RECORD part
        string name;
        num weight;
        pos grip;
    ENDRECORD
    ALIAS num level;
    CONST num big := 8388608;
    VAR num grid{2,3} := [[1,2,3],[4,5,6]];
    VAR num cube{2,2,2};
    VAR part parts{2};
    VAR robtarget p10 := [[100,200,300],[1,0,0,0],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]];
    PERS num counter := 0;
    VAR string s := "abc";

    PROC main()
        VAR pos a := [1,2,3];
        VAR pos b;
        VAR level lv := 3;
        VAR dnum d := 4294967295;
        VAR part one := ["bolt", 0.5, [10,20,30]];
        ! num is a 32-bit float: integers are exact to 8388608.
        TPWrite "big+1=" \Num:=big + 1;
        TPWrite "lost=" \Num:=(big * 2 + 1) - big * 2;
        TPWrite "third=" \Num:=1 / 3;
        TPWrite "dnum=" \Dnum:=d;
        TPWrite "dnum+1=" \Dnum:=d + 1;
        TPWrite "7 DIV 2=" \Num:=7 DIV 2;
        TPWrite "-7 MOD 3=" \Num:=-7 MOD 3;
        ! Value semantics: b is a copy.
        b := a;
        b.x := 100;
        TPWrite "a=" \Pos:=a;
        TPWrite "b=" \Pos:=b;
        TPWrite "a+b=" \Pos:=a + b;
        TPWrite "a*2=" \Pos:=a * 2;
        grid{2,3} := grid{1,1} + grid{2,2};
        TPWrite "grid{2,3}=" \Num:=grid{2,3};
        cube{2,1,2} := 7;
        TPWrite "cube=" \Num:=cube{2,1,2} + cube{1,1,1};
        parts{2} := one;
        parts{2}.grip.z := 99;
        TPWrite parts{2}.name + " " + ValToStr(parts{2}.grip) + " " + ValToStr(one.grip);
        p10.trans.x := p10.trans.x + 5;
        TPWrite "p10=" \Pos:=p10.trans;
        TPWrite "extax=" \Num:=p10.extax.eax_a;
        TPWrite "level=" \Num:=lv;
        counter := counter + 1;
        TPWrite "counter=" \Num:=counter;
        TPWrite "v100=" \Num:=v100.v_tcp;
        TPWrite "z10=" \Num:=z10.pzone_tcp;
        TPWrite "tool0 mass=" \Num:=tool0.tload.mass;
        TPWrite "fine=" \Bool:=fine.finep;
        TPWrite "wobj0 ufprog=" \Bool:=wobj0.ufprog;
        TPWrite "stEmpty=" + stEmpty + "|";
        TPWrite "equal=" \Bool:=a = [1,2,3];
        TPWrite "s=" + s + s;
        TPWrite "dims=" \Num:=Dim(grid, 1) * 10 + Dim(grid, 2);
    ENDPROC
ENDMODULE
